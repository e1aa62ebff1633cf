// SPDX-License-Identifier: GPL-3.0-or-later
// The Control workspace as a window: it fits an ordinary width, and the tab and the bus monitor
// the user last set come back.
#include "control/busmonitorpanel.h"
#include "control/controlworkspace.h"
#include "control/healthpanel.h"

#include "clickon.h"

#include <QCheckBox>
#include <QScopeGuard>
#include <QSettings>
#include <QTabWidget>

#include <gtest/gtest.h>

using namespace dextra;

TEST(ControlWorkspace, FitsAnOrdinaryWindowWithoutScrollingSideways)
{
    // Every tab's page counts towards the minimum width: one unwrapped note once made it
    // 1429 px, wider than the default window.
    ControlWorkspace w;
    w.show();
    EXPECT_LE(w.minimumSizeHint().width(), 1200);
}

TEST(ControlWorkspace, TheTabAndTheBusMonitorLastSetWithTheMouseComeBack)
{
    // The other tests of this process start from the defaults again.
    const auto forget = qScopeGuard([] {
        QSettings().remove(QStringLiteral("control/tab"));
        QSettings().remove(QStringLiteral("control/monitorOn"));
    });
    {
        ControlWorkspace w;
        w.show();
        auto *tabs = w.findChild<QTabWidget *>();
        ASSERT_TRUE(tabs);
        EXPECT_EQ(tabs->currentIndex(), 0) << "Live, the first time";
        ASSERT_NO_FATAL_FAILURE(clickTab(w.busMonitorPanel()));
        auto *on = child<QCheckBox>(w.busMonitorPanel(), "monitorOn");
        ASSERT_TRUE(on && !on->isChecked()) << "off, the first time";
        click(on);
        ASSERT_TRUE(on->isChecked());
        ASSERT_NO_FATAL_FAILURE(clickTab(w.healthPanel()));
    }
    ControlWorkspace again;
    again.show();
    EXPECT_EQ(again.findChild<QTabWidget *>()->currentWidget(), again.healthPanel());
    EXPECT_TRUE(child<QCheckBox>(again.busMonitorPanel(), "monitorOn")->isChecked());
    EXPECT_TRUE(child(again.busMonitorPanel(), "capture")->isEnabled()) << "the monitor records again";
    // A name the app no longer knows (a settings file from another version) opens Live.
    QSettings().setValue(QStringLiteral("control/tab"), QStringLiteral("no-such-tab"));
    ControlWorkspace other;
    EXPECT_EQ(other.findChild<QTabWidget *>()->currentIndex(), 0);
}
