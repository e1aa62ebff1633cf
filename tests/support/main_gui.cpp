// SPDX-License-Identifier: GPL-3.0-or-later
// GoogleTest main for widget tests: a QApplication on the offscreen platform (unless a platform
// is chosen), and QSettings in a throw-away folder so a test run never touches the user's
// settings nor depends on them.
#include "guienvironment.h"

#include <QApplication>

#include <gtest/gtest.h>

int main(int argc, char **argv)
{
    const ThrowAwayGuiEnvironment environment;
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("DextraTests"));
    QApplication::setApplicationName(QStringLiteral("dextra-widget-tests"));
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
