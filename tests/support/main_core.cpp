// SPDX-License-Identifier: GPL-3.0-or-later
// GoogleTest main for headless tests: a QCoreApplication, so Qt event-loop code
// (timers, queued signals, QSignalSpy::wait) works, and nothing needs a display.
#include <QCoreApplication>

#include <gtest/gtest.h>

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
