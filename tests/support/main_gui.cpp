// SPDX-License-Identifier: GPL-3.0-or-later
// GoogleTest main for widget tests: a QApplication on the offscreen platform (unless a platform
// is chosen), and QSettings in a throw-away folder so a test run never touches the user's
// settings nor depends on them, cleared before every test so none starts from what another left
// (a tab, a baud rate, a recent file).
#include "guienvironment.h"

#include <QApplication>
#include <QSettings>

#include <gtest/gtest.h>

namespace {

class FreshSettings : public ::testing::EmptyTestEventListener
{
    void OnTestStart(const ::testing::TestInfo &) override { QSettings().clear(); }
};

} // namespace

int main(int argc, char **argv)
{
    const ThrowAwayGuiEnvironment environment;
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("DextraTests"));
    QApplication::setApplicationName(QStringLiteral("dextra-widget-tests"));
    ::testing::InitGoogleTest(&argc, argv);
    ::testing::UnitTest::GetInstance()->listeners().Append(new FreshSettings);
    return RUN_ALL_TESTS();
}
