// SPDX-License-Identifier: GPL-3.0-or-later
// The Recordings workspace with real mouse events: a log the logger wrote is opened on a worker
// thread, zoomed, panned, read with the cursor, exported; damaged files are refused.
#include "design/designworkspace.h"
#include "recording/recordingplot.h"
#include "recording/recordingsworkspace.h"
#include "shell/mainwindow.h"
#include "shell/recordingstab.h"

#include "dextra/device/buscontroller.h"
#include "dextra/device/datalogger.h"
#include "dextra/device/transport.h"

#include <QAction>
#include <QApplication>
#include <QFile>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QMimeData>
#include <QPushButton>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QWheelEvent>

#include <gtest/gtest.h>

#include <cstdio>

#include "waitfor.h"

using namespace dextra;

namespace {

/// 2 s of the simulated hand at 500 Hz with a flexion command half-way (the logger's own file).
QString recordLog(const QTemporaryDir &dir)
{
    const QString path = dir.filePath(QStringLiteral("run.csv"));
    SimTransport sim;
    EXPECT_TRUE(sim.open());
    BusController bus(sim);
    (void)bus.setTorque(1, true);
    LogOptions o;
    o.rate = 500;
    DataLogger logger(bus, o);
    EXPECT_TRUE(logger.openCsv(path));
    for (int i = 0; i < 1000; ++i) {
        if (i == 300) {
            (void)bus.setGoal(1, 2465);
            logger.addEvent(QStringLiteral("goal 1 2465"));
        }
        EXPECT_TRUE(logger.step().ok());
    }
    logger.finish();
    return path;
}

void wheel(QWidget *w, QPoint at, int delta)
{
    QWheelEvent e(at, w->mapToGlobal(at), QPoint(), QPoint(0, delta), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase,
                  false);
    QApplication::sendEvent(w, &e);
}

struct Workspace : ::testing::Test
{
    QTemporaryDir dir;
    RecordingsWorkspace w;
    QStringList messages;

    void SetUp() override
    {
        w.setMessageSink([this](const QString &, const QString &text) { messages << text; });
        w.resize(1100, 800);
        w.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
    }

    bool openAndWait(const QString &path)
    {
        QSignalSpy opened(&w, &RecordingsWorkspace::opened);
        QSignalSpy failed(&w, &RecordingsWorkspace::failed);
        if (!w.open(path))
            return false;
        waitFor([&] { return !opened.isEmpty() || !failed.isEmpty(); }, 20000);
        return !opened.isEmpty();
    }
};

} // namespace

TEST_F(Workspace, OpensALogOnAWorkerThreadWithItsHeaderAndPlots)
{
    ASSERT_TRUE(openAndWait(recordLog(dir)));
    ASSERT_EQ(w.count(), 1);
    EXPECT_FALSE(w.isLoading());
    EXPECT_EQ(w.list()->count(), 1);
    EXPECT_EQ(w.list()->item(0)->text(), QStringLiteral("run.csv"));
    EXPECT_TRUE(w.details()->text().contains(QStringLiteral("1000")));
    EXPECT_TRUE(w.details()->text().contains(QStringLiteral("transport")));
    RecordingPlot *position = w.plots()[0];
    ASSERT_EQ(position->series().size(), 2u);
    EXPECT_EQ(position->yTitle(), RecordingsWorkspace::tr("Position (steps)"));
    EXPECT_TRUE(position->isVisible());
    // The flexion command moved servo 1: the plot's range spans the travel.
    const auto [lo, hi] = position->yRange();
    EXPECT_GT(hi - lo, 250);
    EXPECT_TRUE(messages.isEmpty()) << messages.join(QLatin1Char('\n')).toStdString();
}

TEST_F(Workspace, WheelZoomsDragPansDoubleClickResetsAndThePlotsFollowEachOther)
{
    ASSERT_TRUE(openAndWait(recordLog(dir)));
    RecordingPlot *plot = w.plots()[0];
    RecordingPlot *other = w.plots()[1];
    const double full = plot->dataEnd() - plot->dataStart();
    EXPECT_DOUBLE_EQ(plot->viewEnd() - plot->viewStart(), full);

    const QPoint centre = plot->rect().center();
    wheel(plot, centre, 240); // two notches in
    const double zoomed = plot->viewEnd() - plot->viewStart();
    EXPECT_NEAR(zoomed, full * 0.64, full * 0.01);
    EXPECT_DOUBLE_EQ(other->viewStart(), plot->viewStart()); // linked time axes
    EXPECT_DOUBLE_EQ(other->viewEnd(), plot->viewEnd());

    const double before = plot->viewStart();
    QTest::mousePress(plot, Qt::LeftButton, Qt::NoModifier, centre);
    QTest::mouseMove(plot, centre + QPoint(100, 0));
    QTest::mouseRelease(plot, Qt::LeftButton, Qt::NoModifier, centre + QPoint(100, 0));
    EXPECT_LT(plot->viewStart(), before); // dragging right shows earlier times
    EXPECT_NEAR(plot->viewEnd() - plot->viewStart(), zoomed, 1e-9);
    EXPECT_DOUBLE_EQ(other->viewStart(), plot->viewStart());

    // Shift+drag: zoom to the box.
    QTest::mousePress(plot, Qt::LeftButton, Qt::ShiftModifier, centre - QPoint(50, 0));
    QTest::mouseMove(plot, centre + QPoint(50, 0));
    QTest::mouseRelease(plot, Qt::LeftButton, Qt::ShiftModifier, centre + QPoint(50, 0));
    EXPECT_LT(plot->viewEnd() - plot->viewStart(), zoomed / 3);

    QTest::mouseDClick(plot, Qt::LeftButton, Qt::NoModifier, centre);
    EXPECT_DOUBLE_EQ(plot->viewEnd() - plot->viewStart(), full);
    EXPECT_DOUBLE_EQ(other->viewEnd() - other->viewStart(), full);

    QTest::mouseMove(plot, centre);
    EXPECT_TRUE(plot->readout().contains(QStringLiteral("ID 1"))) << plot->readout().toStdString();
    EXPECT_TRUE(plot->readout().contains(QStringLiteral("ID 2")));
}

TEST_F(Workspace, ExportsOnlyTheVisibleRange)
{
    const QString log = recordLog(dir);
    ASSERT_TRUE(openAndWait(log));
    RecordingPlot *plot = w.plots()[0];
    plot->setView(0.5, 0.7);
    const QString out = dir.filePath(QStringLiteral("range.csv"));
    ASSERT_TRUE(w.exportVisibleRange(out));
    QFile f(out);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = f.readAll().trimmed().split('\n');
    ASSERT_GE(lines.size(), 3);
    EXPECT_TRUE(lines[1].startsWith("time_s,id1_ok,id1_position"));
    int rows = 0;
    for (qsizetype i = 2; i < lines.size(); ++i, ++rows) {
        const double t = lines[i].split(',').constFirst().toDouble();
        EXPECT_GE(t, 0.5);
        EXPECT_LE(t, 0.7);
    }
    std::size_t expected = 0;
    for (double t : w.recording(0).time())
        expected += t >= 0.5 && t <= 0.7 ? 1 : 0;
    EXPECT_EQ(std::size_t(rows), expected);
    EXPECT_GT(rows, 90);
}

TEST_F(Workspace, RefusesADamagedFileWithTheReaderReasonAndMarksACutOne)
{
    const QString log = recordLog(dir);
    QFile f(log);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray bytes = f.readAll();
    f.close();

    const QString damaged = dir.filePath(QStringLiteral("damaged.csv"));
    QFile d(damaged);
    ASSERT_TRUE(d.open(QIODevice::WriteOnly));
    d.write(QByteArray(bytes).replace("# dextra-log 1", "# dextra-log 9"));
    d.close();
    EXPECT_FALSE(openAndWait(damaged));
    EXPECT_EQ(w.count(), 0);
    ASSERT_EQ(messages.size(), 1);
    EXPECT_TRUE(messages[0].contains(QStringLiteral("line 1: dextra-log version 9"))) << messages[0].toStdString();

    const QString cut = dir.filePath(QStringLiteral("cut.csv"));
    QFile c(cut);
    ASSERT_TRUE(c.open(QIODevice::WriteOnly));
    c.write(bytes.left(bytes.size() / 2));
    c.close();
    ASSERT_TRUE(openAndWait(cut));
    EXPECT_TRUE(w.list()->item(0)->text().contains(RecordingsWorkspace::tr(" (cut)")));
    EXPECT_TRUE(w.details()->text().contains(RecordingsWorkspace::tr(
        "The file ends inside a row (an unplug or a crash): loaded up to the last complete row.")));
}

TEST_F(Workspace, CancelStopsALoadAndLosesNothingOpen)
{
    ASSERT_TRUE(openAndWait(recordLog(dir)));
    // A large log (a million rows) so the load is still under way when Cancel is clicked.
    const QString big = dir.filePath(QStringLiteral("big.csv"));
    {
        QFile f(big);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("# dextra-log 1\ntime_s,id1_ok,id1_position,id1_theta_rad,event\n");
        QByteArray chunk;
        char line[96];
        for (int i = 0; i < 1'000'000; ++i)
            chunk.append(line, std::snprintf(line, sizeof line, "%.6f,1,%d,%.6f,\n", i * 1e-3, 2048 + i % 50, 1.5));
        f.write(chunk);
    }
    QSignalSpy failed(&w, &RecordingsWorkspace::failed);
    ASSERT_TRUE(w.open(big));
    EXPECT_TRUE(w.cancelButton()->isVisibleTo(&w));
    QTest::mouseClick(w.cancelButton(), Qt::LeftButton);
    ASSERT_TRUE(waitFor([&] { return !w.isLoading(); }, 20000));
    ASSERT_EQ(failed.size(), 1);
    EXPECT_TRUE(failed[0][0].toString().contains(QStringLiteral("cancelled")));
    EXPECT_EQ(w.count(), 1); // the recording opened before stays
    EXPECT_FALSE(w.cancelButton()->isVisibleTo(&w));
}

TEST(RecordingsTab, FileMenuAndADroppedCsvOpenTheRecordingsWorkspace)
{
    QTemporaryDir dir;
    const QString log = recordLog(dir);
    MainWindow window;
    RecordingsWorkspace *recordings = installRecordingsWorkspace(window);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    QAction *open = window.findChild<QAction *>(QStringLiteral("openRecordingAction"));
    ASSERT_NE(open, nullptr);
    EXPECT_TRUE(window.fileMenu()->actions().contains(open));
    recordings->setOpenPathQuestion([&](const QString &, const QString &) { return log; });
    QSignalSpy opened(recordings, &RecordingsWorkspace::opened);
    open->trigger();
    EXPECT_EQ(window.workspaces()->currentWidget(), recordings);
    ASSERT_TRUE(opened.wait(20000));

    // Dropping a .csv on the window opens it as a recording, not as a design.
    window.workspaces()->setCurrentIndex(0);
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(log)});
    const QPoint at(100, 100);
    QDragEnterEvent enter(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&window, &enter);
    EXPECT_TRUE(enter.isAccepted());
    QDropEvent drop(QPointF(at), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&window, &drop);
    EXPECT_TRUE(drop.isAccepted());
    EXPECT_EQ(window.workspaces()->currentWidget(), recordings);
    ASSERT_TRUE(opened.wait(20000));
    EXPECT_EQ(recordings->count(), 2);
    EXPECT_FALSE(window.design()->isModified());
}

// The whole view of data from 0.1 s to 0.7 s starts at 0.1 s exactly: 0.7 − (0.7 − 0.1) rounds
// below 0.1, which once put the view an ulp before the data (and broke std::clamp's contract).
TEST(RecordingPlot, TheWholeViewStartsAtTheDataEvenWhereTheSpanRounds)
{
    const std::vector<double> time{0.1, 0.4, 0.7};
    const std::vector<double> values{1, 2, 3};
    RecordingPlot plot;
    plot.setData({{QStringLiteral("s"), Qt::black, time, values}});
    EXPECT_EQ(plot.viewStart(), 0.1);
    EXPECT_GE(plot.viewEnd(), 0.7 - 1e-12);
    plot.setView(-5, 50);
    EXPECT_EQ(plot.viewStart(), 0.1);
}
