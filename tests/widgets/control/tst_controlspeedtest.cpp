// SPDX-License-Identifier: GPL-3.0-or-later
// The Speed test tab: a run against the simulated hand and its table, and the outliers shown and
// left out of the summary.
#include "control/controlworkspace.h"
#include "control/speedtestpanel.h"

#include "connecttosim.h"
#include "waitfor.h"

#include <QApplication>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QTabWidget>
#include <QTableWidget>
#include <QTest>

#include <gtest/gtest.h>

using namespace dextra;

TEST(ControlWorkspace, SpeedTestTabRunsAndExports)
{
    ControlWorkspace w;
    w.show();
    ASSERT_TRUE(connectToSim(w));
    ASSERT_TRUE(waitFor([&] { return shownPosition(w, 0) > 0; }));
    SpeedTestPanel *panel = w.speedTestPanel();
    panel->findChild<QSpinBox *>()->setValue(1);
    QPushButton *run = panel->findChild<QPushButton *>(QStringLiteral("runSpeedTest"));
    ASSERT_TRUE(run->isEnabled());
    run->click();
    ASSERT_TRUE(waitFor([&] { return !panel->result().trials.empty(); }, 10000));
    const SpeedTestResult &r = panel->result();
    if (const QByteArray shot = qgetenv("DEXTRA_SCREENSHOT"); !shot.isEmpty()) {
        w.findChild<QTabWidget *>()->setCurrentWidget(panel);
        QApplication::processEvents(); // the tab's layout
        w.grab().save(QString::fromLocal8Bit(shot));
    }
    EXPECT_TRUE(r.hasFlex);
    EXPECT_NEAR(r.latency.mean, 0.018, 0.003); // real time: a loaded machine adds jitter
    EXPECT_NEAR(r.flexion.mean, 0.054, 0.006);
    const QByteArray text = speedTestTable(r, outlierRuleText(r.timingResolution));
    EXPECT_TRUE(text.contains("trial,latency_ms"));
    EXPECT_TRUE(text.contains("\nmean,"));
    EXPECT_FALSE(text.contains("nan"));
}

TEST(ControlWorkspace, SpeedTestPanelShowsTheOutliersAndLeavesThemOutOfTheSummary)
{
    SpeedTestResult r;
    for (int i = 0; i < 6; ++i) {
        TrialTimings t;
        t.latency = 0.018 + 0.0001 * i;
        t.extensionLatency = 0.018;
        t.motorFlexion = 0.062;
        t.motorExtension = 0.110;
        r.trials.push_back(t);
    }
    r.trials[2].latency = 0.116;
    r.trials[2].motorFlexion = 0; // not timed
    r.timingResolution = 0.001;
    ASSERT_EQ(flagOutliers(r.trials, r.timingResolution), 1);
    summarise(r);
    SpeedTestPanel panel;
    panel.resize(1000, 600);
    panel.show();
    panel.showResult(r);
    QTableWidget *trials = panel.trialsTable();
    ASSERT_EQ(trials->rowCount(), 6);
    EXPECT_TRUE(trials->item(2, 4)->text().contains(QStringLiteral("motor flexion not timed"))) << trials->item(2, 4)->text().toStdString();
    EXPECT_EQ(trials->item(2, 2)->text(), QStringLiteral("—")); // no made-up 0.0 ms
    EXPECT_EQ(trials->item(1, 4)->text(), QStringLiteral("—"));
    EXPECT_NE(trials->item(2, 0)->foreground().color(), trials->item(1, 0)->foreground().color());
    auto *excluded = panel.findChild<QLabel *>(QStringLiteral("speedTestExcluded"));
    ASSERT_TRUE(excluded);
    EXPECT_TRUE(excluded->text().startsWith(QStringLiteral("1 of 6"))) << excluded->text().toStdString();
    // The summary is over the five included trials.
    EXPECT_NEAR(r.latency.mean, 0.01826, 1e-5);
    const QByteArray csv = speedTestTable(r, outlierRuleText(r.timingResolution));
    EXPECT_TRUE(csv.contains("# outliers: 1 of 6 trials excluded")) << csv.toStdString();
    EXPECT_TRUE(csv.contains("motor_extension_ms,excluded,excluded_reason\n"));
    EXPECT_TRUE(csv.contains("\n3,116.000,18.000,,,,,110.000,1,\"motor flexion not timed")) << csv.toStdString();
    EXPECT_TRUE(csv.contains("\nmean,18.260,")) << csv.toStdString();
    EXPECT_FALSE(csv.contains("nan"));
}
