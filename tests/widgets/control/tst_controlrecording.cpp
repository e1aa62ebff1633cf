// SPDX-License-Identifier: GPL-3.0-or-later
// Recording and the live plot: a CSV with the commands as markers, Record and Stop without a ghost
// trace, the plot zoomed, panned and box-zoomed off the newest samples and following them again.
#include "control/controlworkspace.h"
#include "control/servopanel.h"
#include "recording/recordingplot.h"

#include "connecttosim.h"
#include "waitfor.h"

#include <QApplication>
#include <QCheckBox>
#include <QFile>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QWheelEvent>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace dextra;

namespace {

/// What the recording holds so far: the rows it has flushed.
QByteArray fileText(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

} // namespace

TEST(ControlWorkspace, RecordsACsvWithCommandMarkers)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("rec.csv"));
    {
        ControlWorkspace w;
        w.setRecordPathProvider([path] { return path; });
        w.show();
        ASSERT_TRUE(connectToSim(w));
        ASSERT_TRUE(waitFor([&] { return shownPosition(w, 1) > 0; }));
        w.findChild<QPushButton *>(QStringLiteral("record"))->click();
        ASSERT_TRUE(waitFor([&] { return fileText(path).contains("id1_voltage"); })); // its header is written
        w.servoPanel(1)->findChild<QCheckBox *>(QStringLiteral("torque"))->click();
        ASSERT_TRUE(waitForTorqueOn(w, 2));
        w.rock();
        ASSERT_TRUE(waitFor([&] { return fileText(path).contains("goal 1 2465"); }, 10000)); // the marker's row
        w.findChild<QPushButton *>(QStringLiteral("record"))->click(); // stop
        ASSERT_TRUE(waitFor([&] { return fileText(path).contains("# stopped"); }, 10000));
    } // destruction disconnects and switches torque off
    const QByteArray all = fileText(path);
    EXPECT_TRUE(all.contains("goal 1 2465; goal 2 1672"));
    EXPECT_TRUE(all.contains("id1_voltage"));
    EXPECT_TRUE(all.endsWith('\n'));
}

TEST(ControlWorkspace, RecordThenStopLeavesNoGhostTrace)
{
    // Stop restarts polling with a new logger whose clock starts at 0, while the old logger's
    // last rows are still on their way: they once landed seconds in the future and the plot
    // drew a flat line across the whole window back to them.
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("ghost.csv"));
    ControlWorkspace w;
    w.setRecordPathProvider([path] { return path; });
    w.resize(1000, 700);
    w.show();
    ASSERT_TRUE(connectToSim(w));
    ASSERT_TRUE(waitFor([&] { return w.plotData(0).size() > 100; }));
    auto *record = w.findChild<QPushButton *>(QStringLiteral("record"));
    auto *plot = w.findChild<RecordingPlot *>(QStringLiteral("livePlot"));
    ASSERT_TRUE(record && plot);
    for (int round = 0; round < 3; ++round) {
        QTest::mouseClick(record, Qt::LeftButton); // record for 0.3 s of the hand's clock
        ASSERT_TRUE(waitForHandTime(w, 0, 0.3));
        QTest::mouseClick(record, Qt::LeftButton); // stop, and poll for as long
        ASSERT_TRUE(waitForHandTime(w, 0, 0.3));
    }
    // No more rows after this: the plot's next refresh shows the newest of them.
    w.disconnectFromHand();
    const auto newest = [&] {
        double t = -HUGE_VAL;
        for (int motor = 0; motor < 2; ++motor)
            if (const QList<QPointF> trace = w.plotData(motor); !trace.isEmpty())
                t = std::max(t, trace.last().x());
        return t;
    };
    ASSERT_TRUE(waitFor([&] { return plot->viewEnd() == newest(); }));
    EXPECT_TRUE(plot->isFollowing());
    // The newest 5 s (all of it while there is less).
    EXPECT_NEAR(plot->viewEnd() - plot->viewStart(), std::min(5.0, plot->dataEnd() - plot->dataStart()), 1e-9);
    for (int motor = 0; motor < 2; ++motor) {
        const QList<QPointF> trace = w.plotData(motor);
        ASSERT_GT(trace.size(), 100);
        for (qsizetype i = 1; i < trace.size(); ++i)
            ASSERT_GE(trace[i].x(), trace[i - 1].x()) << "motor " << motor + 1 << ", point " << i;
        // Every point the plot holds lies at or before the shown window's end (now).
        const RecordingPlot::Series &shown = plot->series()[std::size_t(motor)];
        ASSERT_FALSE(shown.time.empty());
        for (double t : shown.time)
            EXPECT_LE(t, plot->viewEnd());
    }
}

// The live plot is the Recordings workspace's plot: wheel, drag and box zoom stop it following
// the newest samples, the pointer reads both motors, a double-click follows again.
TEST(ControlWorkspace, LivePlotZoomsPansAndBoxZoomsThenFollowsAgain)
{
    ControlWorkspace w;
    w.resize(1000, 700);
    w.show();
    ASSERT_TRUE(connectToSim(w));
    auto *plot = w.findChild<RecordingPlot *>(QStringLiteral("livePlot"));
    ASSERT_NE(plot, nullptr);
    ASSERT_TRUE(plot->isVisible());
    // More than the 5 s window, so the plot scrolls.
    ASSERT_TRUE(waitFor([&] { return plot->isFollowing() && plot->viewStart() > plot->dataStart(); }, 30000));
    EXPECT_NEAR(plot->viewEnd() - plot->viewStart(), 5.0, 1e-9);
    const QPoint centre = plot->rect().center();

    QWheelEvent in(QPointF(centre), QPointF(plot->mapToGlobal(centre)), QPoint(), QPoint(0, 240), Qt::NoButton,
                   Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(plot, &in); // two notches in
    EXPECT_FALSE(plot->isFollowing());
    const double t0 = plot->viewStart(), t1 = plot->viewEnd();
    EXPECT_NEAR(t1 - t0, 5.0 * 0.64, 0.01);
    const double end = plot->dataEnd();
    // Samples keep coming, and the plot takes them in (each refresh that brings data redraws)…
    ASSERT_TRUE(waitFor([&] { return plot->dataEnd() > end + 0.2; }));
    EXPECT_EQ(plot->viewStart(), t0); // but the view stays where the user put it
    EXPECT_EQ(plot->viewEnd(), t1);

    QTest::mousePress(plot, Qt::LeftButton, Qt::NoModifier, centre);
    QTest::mouseMove(plot, centre + QPoint(100, 0));
    QTest::mouseRelease(plot, Qt::LeftButton, Qt::NoModifier, centre + QPoint(100, 0));
    EXPECT_LT(plot->viewStart(), t0); // dragging right shows earlier times
    EXPECT_NEAR(plot->viewEnd() - plot->viewStart(), t1 - t0, 1e-9);

    const double span = plot->viewEnd() - plot->viewStart();
    QTest::mousePress(plot, Qt::LeftButton, Qt::ShiftModifier, centre - QPoint(50, 0));
    QTest::mouseMove(plot, centre + QPoint(50, 0));
    QTest::mouseRelease(plot, Qt::LeftButton, Qt::ShiftModifier, centre + QPoint(50, 0));
    EXPECT_LT(plot->viewEnd() - plot->viewStart(), span / 3);
    EXPECT_FALSE(plot->isFollowing());

    QTest::mouseMove(plot, centre);
    EXPECT_TRUE(plot->readout().contains(QStringLiteral("Motor 1"))) << plot->readout().toStdString();
    EXPECT_TRUE(plot->readout().contains(QStringLiteral("Motor 2"))) << plot->readout().toStdString();

    QTest::mouseDClick(plot, Qt::LeftButton, Qt::NoModifier, centre);
    EXPECT_TRUE(plot->isFollowing());
    const double followed = plot->dataEnd();
    ASSERT_TRUE(waitFor([&] { return plot->viewEnd() > followed; })); // moving with the samples again
    EXPECT_NEAR(plot->viewEnd() - plot->viewStart(), 5.0, 1e-9);
}
