// SPDX-License-Identifier: GPL-3.0-or-later
// The Recordings workspace with real mouse events: a log the logger wrote is opened on a worker
// thread, zoomed, panned, read with the cursor, exported; damaged files are refused.
#include "design/analysisplots.h"
#include "design/designcanvas.h"
#include "design/designmodel.h"
#include "design/designworkspace.h"
#include "common/plotwidget.h"
#include "recording/recordingplot.h"
#include "recording/recordingsworkspace.h"
#include "shell/mainwindow.h"
#include "shell/recordingstab.h"
#include "control/speedtestpanel.h"

#include "dextra/sim/simtransport.h"
#include "dextra/bus/buscontroller.h"
#include "dextra/bus/datalogger.h"
#include "dextra/bus/speedtest.h"
#include "dextra/bus/transport.h"
#include "dextra/play/latency.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QFile>
#include <QGraphicsPathItem>
#include <QImage>
#include <QLabel>
#include <QLocale>
#include <QListWidget>
#include <QMenu>
#include <QMimeData>
#include <QPushButton>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <QWheelEvent>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "waitfor.h"

using namespace dextra;

namespace {

/// 2 s of the simulated hand at 500 Hz with a flexion command half-way (the logger's own file).
QString recordLog(const QTemporaryDir &dir, const QString &name = QStringLiteral("run.csv"),
                  const std::optional<DesignDocument> &design = std::nullopt)
{
    const QString path = dir.filePath(name);
    SimTransport sim;
    EXPECT_TRUE(sim.open());
    BusController bus(sim);
    (void)bus.setTorque(1, true);
    LogOptions o;
    o.rate = 500;
    DataLogger logger(bus, o);
    logger.setFlexSource(&sim.flexSource());
    if (design)
        logger.setDesignJson(compactDesignJson(*design));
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
        QSignalSpy analysed(&w, &RecordingsWorkspace::analysed);
        if (!w.open(path))
            return false;
        waitFor([&] { return !opened.isEmpty() || !failed.isEmpty(); }, 20000);
        if (!opened.isEmpty()) // and its as-built report, computed after it is shown
            waitFor([&] { return !analysed.isEmpty(); }, 20000);
        return !opened.isEmpty() && !analysed.isEmpty();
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

TEST_F(Workspace, OpensASpeedTestCsvAndAPlayLatencyLogRecognisedByTheirHeader)
{
    // The speed test's own CSV export, of a run on the simulated hand.
    SimTransport sim;
    ASSERT_TRUE(sim.open());
    BusController bus(sim);
    SpeedTestOptions o;
    o.trials = 3;
    o.flexSource = &sim.flexSource();
    Result<SpeedTestResult> result = runSpeedTest(bus, o);
    ASSERT_TRUE(result) << result.errorString().toStdString();
    const QString speedPath = dir.filePath(QStringLiteral("speed.csv"));
    QFile speed(speedPath);
    ASSERT_TRUE(speed.open(QIODevice::WriteOnly));
    speed.write(speedTestTable(*result, outlierRuleText(result->timingResolution)));
    speed.close();
    ASSERT_TRUE(openAndWait(speedPath)) << messages.join(QLatin1Char('\n')).toStdString();
    EXPECT_EQ(w.recording(0).format, Recording::Format::SpeedTest);
    EXPECT_EQ(w.recording(0).rows, result->bandTime.size());
    RecordingPlot *band = w.plots()[0];
    ASSERT_EQ(band->series().size(), 2u);
    EXPECT_EQ(band->series()[0].name, RecordingsWorkspace::tr("flexion"));
    // The band read back: the flexion mean at 0.2 s after the command, to the CSV's 5 decimals.
    EXPECT_NEAR(band->series()[0].values[200], result->flexionBand[200].mean, 1e-5);
    EXPECT_NEAR(band->dataEnd(), result->bandTime.back(), 1e-9);
    EXPECT_TRUE(band->isVisible());
    EXPECT_FALSE(w.plots()[2]->isVisible());
    EXPECT_TRUE(w.details()->text().contains(QStringLiteral("3 trial"))) << w.details()->text().toStdString();
    EXPECT_TRUE(w.details()->text().contains(QStringLiteral("latency_ms: ") + QString::number(result->latency.mean * 1000, 'f', 3)))
        << w.details()->text().toStdString();

    // A Play latency log with two throws, one of them refused by the output.
    const QString latencyPath = dir.filePath(QStringLiteral("latency.csv"));
    {
        LatencyLogWriter log;
        ASSERT_TRUE(log.open(latencyPath, {QStringLiteral("output: sim")}));
        play::ThrowLatency a;
        a.throwIndex = 1;
        a.received = 10.5;
        a.sent = true;
        a.toCommand = 0.004;
        a.toArrival = 0.120;
        a.output = QStringLiteral("sim");
        play::ThrowLatency b = a;
        b.throwIndex = 2;
        b.received = 12.25;
        b.sent = false;
        b.toArrival.reset();
        b.error = QStringLiteral("link down, \"bus\"");
        ASSERT_TRUE(log.write(play::latencyRecord(a)));
        ASSERT_TRUE(log.write(play::latencyRecord(b)));
    }
    ASSERT_TRUE(openAndWait(latencyPath)) << messages.join(QLatin1Char('\n')).toStdString();
    ASSERT_EQ(w.count(), 2);
    const Recording &throws = w.recording(1);
    EXPECT_EQ(throws.format, Recording::Format::PlayLatency);
    ASSERT_EQ(throws.rows, 2u);
    RecordingPlot *latency = w.plots()[0];
    EXPECT_EQ(latency->yTitle(), RecordingsWorkspace::tr("Latency (ms)"));
    ASSERT_EQ(latency->series().size(), 3u);
    EXPECT_DOUBLE_EQ(latency->series()[2].values[0], 124.0); // total = 4 + 120 ms
    EXPECT_TRUE(std::isnan(latency->series()[2].values[1]));   // not sent: no arrival, never 0
    ASSERT_EQ(throws.events.size(), 2u);
    EXPECT_TRUE(throws.events[1].text.contains(QStringLiteral("link down, \"bus\""))) << throws.events[1].text.toStdString();

    // Back to the speed test: its titles again, not the latency log's.
    w.setCurrentIndex(0);
    EXPECT_NE(w.plots()[0]->yTitle(), RecordingsWorkspace::tr("Latency (ms)"));

    // A damaged table is refused with its line.
    const QString damaged = dir.filePath(QStringLiteral("damaged.csv"));
    QFile d(damaged);
    ASSERT_TRUE(d.open(QIODevice::WriteOnly));
    d.write(QByteArray("# dextra play latency log; times in ms\n") + latencyLogColumnLine() + "1,rock,paper,win,1,,x,1,4,120,124,0,0,0,0,sim,\n");
    d.close();
    EXPECT_FALSE(openAndWait(damaged));
    ASSERT_FALSE(messages.isEmpty());
    EXPECT_TRUE(messages.back().contains(QStringLiteral("line 3"))) << messages.back().toStdString();
    EXPECT_TRUE(messages.back().contains(QStringLiteral("received_s"))) << messages.back().toStdString();
}

TEST_F(Workspace, TwoCursorsReadDeltasExportTheirRangeAndThePlotsExportAsPngAndSvg)
{
    ASSERT_TRUE(openAndWait(recordLog(dir)));
    RecordingPlot *plot = w.plots()[0];
    RecordingPlot *other = w.plots()[1];
    const QRect area = plot->rect();
    // Right-clicks at a quarter and at three quarters of the width: before and after the
    // flexion command at 0.6 s.
    const QPoint a(area.left() + area.width() / 6, area.center().y());
    const QPoint b(area.right() - area.width() / 6, area.center().y());
    QTest::mouseClick(plot, Qt::RightButton, Qt::NoModifier, a);
    ASSERT_TRUE(plot->cursorA());
    EXPECT_FALSE(plot->cursorB());
    EXPECT_TRUE(plot->cursorReadout().isEmpty());
    QTest::mouseClick(plot, Qt::RightButton, Qt::NoModifier, b);
    ASSERT_TRUE(plot->cursorB());
    const double ta = *plot->cursorA(), tb = *plot->cursorB();
    EXPECT_LT(ta, 0.6);
    EXPECT_GT(tb, 0.6);
    EXPECT_EQ(other->cursorA(), plot->cursorA()); // linked like the time axes
    EXPECT_EQ(other->cursorB(), plot->cursorB());
    // Δvalue is the series' value at B minus at A: servo 1 flexed, servo 2 stayed.
    const RecordingPlot::Series &id1 = plot->series()[0];
    const double delta = *RecordingPlot::valueAt(id1, tb) - *RecordingPlot::valueAt(id1, ta);
    EXPECT_GT(delta, 100);
    const QString readout = plot->cursorReadout();
    EXPECT_TRUE(readout.contains(QStringLiteral("Δt ") + QLocale().toString(tb - ta, 'f', 4))) << readout.toStdString();
    EXPECT_TRUE(readout.contains(QStringLiteral("ID 1 Δ ") + QLocale().toString(delta, 'g', 6))) << readout.toStdString();
    EXPECT_TRUE(readout.contains(QStringLiteral("ID 2 Δ "))) << readout.toStdString();

    // A third right-click moves the nearer cursor (B), not A.
    const QPoint c(area.right() - area.width() / 4, area.center().y());
    QTest::mouseClick(plot, Qt::RightButton, Qt::NoModifier, c);
    EXPECT_EQ(*plot->cursorA(), ta);
    EXPECT_LT(*plot->cursorB(), tb);

    const QString range = dir.filePath(QStringLiteral("cursors.csv"));
    ASSERT_TRUE(w.exportBetweenCursors(range)) << messages.join(QLatin1Char('\n')).toStdString();
    QFile f(range);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = f.readAll().trimmed().split('\n');
    std::size_t expected = 0;
    for (double t : w.recording(0).time())
        expected += t >= ta && t <= *plot->cursorB() ? 1 : 0;
    ASSERT_EQ(std::size_t(lines.size() - 2), expected);
    EXPECT_GE(lines[2].split(',').constFirst().toDouble(), ta);

    const QString png = dir.filePath(QStringLiteral("plots.png"));
    const QString svg = dir.filePath(QStringLiteral("plots.svg"));
    ASSERT_TRUE(w.exportImage(png)) << messages.join(QLatin1Char('\n')).toStdString();
    ASSERT_TRUE(w.exportImage(svg)) << messages.join(QLatin1Char('\n')).toStdString();
    QImage image(png);
    ASSERT_FALSE(image.isNull());
    int visibleHeight = 0;
    for (RecordingPlot *p : w.plots())
        visibleHeight += p->isVisible() ? p->height() : 0;
    EXPECT_EQ(image.height(), 2 * visibleHeight);
    // Not blank: the series' colour is in it.
    bool hasBlue = false;
    for (int y = 0; y < image.height() && !hasBlue; y += 2)
        for (int x = 0; x < image.width() && !hasBlue; x += 1)
            hasBlue = image.pixelColor(x, y) == QColor(31, 119, 180);
    EXPECT_TRUE(hasBlue);
    QFile s(svg);
    ASSERT_TRUE(s.open(QIODevice::ReadOnly));
    const QByteArray svgText = s.readAll();
    EXPECT_TRUE(svgText.contains("<svg"));
    EXPECT_TRUE(svgText.contains(RecordingsWorkspace::tr("Position (steps)").toUtf8()));

    // Escape removes both cursors; exporting between them then says what to do.
    plot->setFocus();
    QTest::keyClick(plot, Qt::Key_Escape);
    EXPECT_FALSE(plot->cursorA());
    EXPECT_FALSE(other->cursorB());
    EXPECT_FALSE(w.exportBetweenCursors(range));
    EXPECT_TRUE(messages.back().contains(QStringLiteral("two cursors"))) << messages.back().toStdString();
}

TEST_F(Workspace, CtrlClickAnnotatesTheRecordingBesideItAndTheNotesComeBackOnOpen)
{
    const QString log = recordLog(dir);
    ASSERT_TRUE(openAndWait(log));
    QStringList answers{QStringLiteral("palm contact"), QStringLiteral("second note")};
    QStringList asked;
    w.setTextQuestion([&](const QString &, const QString &label, const QString &text) -> std::optional<QString> {
        asked << label + QLatin1Char('|') + text;
        if (answers.isEmpty())
            return std::nullopt;
        return answers.takeFirst();
    });
    RecordingPlot *plot = w.plots()[0];
    const QPoint at(plot->width() / 2, plot->height() / 2);
    QTest::mouseClick(plot, Qt::LeftButton, Qt::ControlModifier, at);
    ASSERT_EQ(w.annotations(0).size(), 1u) << messages.join(QLatin1Char('\n')).toStdString();
    // Drawn where it was clicked, at a time inside the view.
    EXPECT_EQ(plot->annotationNear(at.x()), 0);
    EXPECT_FALSE(plot->annotationNear(at.x() + 40));
    EXPECT_GT(w.annotations(0)[0].time, plot->viewStart());
    EXPECT_LT(w.annotations(0)[0].time, plot->viewEnd());
    EXPECT_EQ(w.annotations(0)[0].text, QStringLiteral("palm contact"));
    // Every plot shows it, and a plain click does not annotate.
    ASSERT_EQ(w.plots()[1]->annotations().size(), 1u);
    QTest::mouseClick(plot, Qt::LeftButton, Qt::NoModifier, at + QPoint(60, 0));
    EXPECT_EQ(w.annotations(0).size(), 1u);
    QTest::mouseClick(plot, Qt::LeftButton, Qt::ControlModifier, at + QPoint(80, 0));
    ASSERT_EQ(w.annotations(0).size(), 2u);

    // Saved beside the log: closed and opened again, the notes are back.
    Result<std::vector<Annotation>> saved = loadAnnotations(log);
    ASSERT_TRUE(saved) << saved.errorString().toStdString();
    EXPECT_EQ(*saved, w.annotations(0));
    w.closeCurrent();
    ASSERT_TRUE(openAndWait(log));
    ASSERT_EQ(w.annotations(0).size(), 2u);
    EXPECT_EQ(w.plots()[0]->annotations().size(), 2u);

    // Ctrl+click on a note edits it (its text offered); an empty text removes it.
    answers = QStringList{QString()};
    QTest::mouseClick(plot, Qt::LeftButton, Qt::ControlModifier, at + QPoint(2, 0));
    EXPECT_TRUE(asked.back().endsWith(QStringLiteral("|palm contact"))) << asked.back().toStdString();
    ASSERT_EQ(w.annotations(0).size(), 1u);
    EXPECT_EQ(w.annotations(0)[0].text, QStringLiteral("second note"));
    EXPECT_EQ(loadAnnotations(log)->size(), 1u);
    // Cancelled: nothing changes.
    QTest::mouseClick(plot, Qt::LeftButton, Qt::ControlModifier, at - QPoint(100, 0));
    EXPECT_EQ(w.annotations(0).size(), 1u);

    // A damaged annotations file: the recording opens, says why, and the file is not overwritten.
    w.closeCurrent();
    QFile damaged(annotationsPath(log));
    ASSERT_TRUE(damaged.open(QIODevice::WriteOnly | QIODevice::Truncate));
    damaged.write("{\"format\": \"dextra-annotations\", \"version\": 1, \"annotations\": [{\"time_s\": \"x\"}]}");
    damaged.close();
    messages.clear();
    ASSERT_TRUE(openAndWait(log));
    ASSERT_FALSE(messages.isEmpty());
    EXPECT_TRUE(messages.back().contains(QStringLiteral("annotations[0].time_s"))) << messages.back().toStdString();
    EXPECT_TRUE(w.annotations(0).empty());
    EXPECT_FALSE(w.setAnnotation(0.5, QStringLiteral("lost?")));
    ASSERT_TRUE(damaged.open(QIODevice::ReadOnly));
    EXPECT_TRUE(damaged.readAll().contains("\"x\""));
}

TEST_F(Workspace, OverlaysEveryOpenRecordingAlignedAtAnEventWithItsBand)
{
    ASSERT_TRUE(openAndWait(recordLog(dir, QStringLiteral("first.csv"))));
    ASSERT_TRUE(openAndWait(recordLog(dir, QStringLiteral("second.csv"))));
    EXPECT_FALSE(w.overlayPlot()->isVisible());
    QComboBox *events = w.overlayEventBox();
    QComboBox *columns = w.overlayColumnBox();
    ASSERT_GE(events->findText(QStringLiteral("goal 1 2465")), 0);
    events->setCurrentIndex(events->findText(QStringLiteral("goal 1 2465")));
    ASSERT_GE(columns->findText(QStringLiteral("id1_position")), 0);
    columns->setCurrentIndex(columns->findText(QStringLiteral("id1_position")));
    auto *button = w.findChild<QPushButton *>(QStringLiteral("overlayButton"));
    ASSERT_TRUE(button && button->isEnabled());
    QTest::mouseClick(button, Qt::LeftButton);
    ASSERT_TRUE(w.overlayPlot()->isVisible()) << messages.join(QLatin1Char('\n')).toStdString();
    const std::vector<RecordingPlot::Series> &series = w.overlayPlot()->series();
    ASSERT_EQ(series.size(), 5u); // two traces, mean, mean − std, mean + std
    EXPECT_TRUE(series[0].name.startsWith(QStringLiteral("first.csv @ ")));
    EXPECT_TRUE(series[1].name.startsWith(QStringLiteral("second.csv @ ")));
    EXPECT_NEAR(w.overlayPlot()->dataStart(), -0.05, 1e-9);
    EXPECT_NEAR(w.overlayPlot()->dataEnd(), 0.4, 1e-6);
    // Before the command the finger rests; 0.3 s after it servo 1 has moved.
    const double before = *RecordingPlot::valueAt(series[2], -0.02);
    const double after = *RecordingPlot::valueAt(series[2], 0.3);
    EXPECT_GT(after - before, 100);
    // Its own time axis: zooming the recordings' plots leaves it alone.
    w.plots()[0]->setView(0.1, 0.2);
    EXPECT_NEAR(w.overlayPlot()->viewStart(), -0.05, 1e-9);

    // An event no recording has: a reason, the overlay stays as it was.
    EXPECT_FALSE(w.showOverlay(QStringLiteral("id1_position"), QStringLiteral("goal 1 1")));
    EXPECT_TRUE(messages.back().contains(QStringLiteral("no event 'goal 1 1'"))) << messages.back().toStdString();
    EXPECT_EQ(w.overlayPlot()->series().size(), 5u);
}

TEST_F(Workspace, ALogWithItsDesignShowsAsBuiltVsAsDesigned)
{
    Result<DesignDocument> doc = loadDesignDocument(QStringLiteral(":/designs/table3.json"));
    ASSERT_TRUE(doc) << doc.errorString().toStdString();
    ASSERT_TRUE(openAndWait(recordLog(dir, QStringLiteral("built.csv"), doc.value())));
    const Result<AsBuiltReport> &shown = w.asBuilt(0);
    ASSERT_TRUE(shown) << shown.errorString().toStdString();
    // The same report compare-log prints, from the same core function.
    Result<AsBuiltReport> direct = compareWithDesign(w.recording(0), doc.value());
    ASSERT_TRUE(direct);
    ASSERT_EQ(shown->motors.size(), direct->motors.size());
    EXPECT_EQ(shown->motors[0].strokeShortfall, direct->motors[0].strokeShortfall);
    const QString details = w.details()->text();
    EXPECT_TRUE(details.contains(QStringLiteral("stroke shortfall ") + QString::number(direct->motors[0].strokeShortfall, 'f', 3)))
        << details.toStdString();
    EXPECT_TRUE(details.contains(QStringLiteral("suggested calibration")) || details.contains(QStringLiteral("no suggested calibration")));

    // A log without its design says nothing about it.
    ASSERT_TRUE(openAndWait(recordLog(dir)));
    EXPECT_FALSE(w.asBuilt(1));
    EXPECT_FALSE(w.details()->text().contains(QStringLiteral("As built")));
}

// "Show on design" draws each motor's measured lever range on the Design workspace's cos φ
// plot and canvas; "Apply suggested calibration" changes the design's motors as one step of
// the undo stack.
TEST(RecordingsTab, ShowOnDesignDrawsTheMeasuredStrokeAndTheSuggestionIsOneUndoableEdit)
{
    QTemporaryDir dir;
    const QString log = recordLog(dir, QStringLiteral("flexion.csv"));
    MainWindow window;
    RecordingsWorkspace *recordings = installRecordingsWorkspace(window);
    window.resize(1400, 900);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    window.workspaces()->setCurrentWidget(recordings);
    QSignalSpy analysed(recordings, &RecordingsWorkspace::analysed);
    ASSERT_TRUE(recordings->open(log));
    ASSERT_TRUE(waitFor([&] { return !analysed.isEmpty(); }, 20000));
    const std::vector<MeasuredTravel> &travel = recordings->travel(0);
    ASSERT_FALSE(travel.empty());
    ASSERT_EQ(travel[0].id, 1);
    ASSERT_GT(travel[0].flexionStep - travel[0].extensionStep, 100); // servo 1 moved to 2465

    DesignModel *model = window.design()->model();
    DesignCanvas *canvas = window.design()->canvas();
    AnalysisPlots *plots = window.design()->plots();
    EXPECT_FALSE(canvas->measuredStrokeItem(0)->isVisible());
    EXPECT_FALSE(recordings->clearFromDesignButton()->isEnabled());
    ASSERT_TRUE(recordings->showOnDesignButton()->isEnabled());
    QTest::mouseClick(recordings->showOnDesignButton(), Qt::LeftButton);
    EXPECT_EQ(recordings->heldIndex(), 0);
    ASSERT_EQ(canvas->measuredStrokes().size(), std::min<std::size_t>(travel.size(), kMaxMeasuredStrokes));
    EXPECT_EQ(canvas->measuredStrokes()[0].from, travel[0].extension);
    EXPECT_EQ(canvas->measuredStrokes()[0].to, travel[0].flexion);
    EXPECT_TRUE(canvas->measuredStrokeItem(0)->isVisible());
    EXPECT_FALSE(canvas->measuredStrokeItem(0)->path().isEmpty());
    // On the cos φ plot: the design's cos φ over the measured range, x from the shown start.
    const DesignAnalysis &a = model->analysis();
    const QList<QPointF> curve = plots->familyPlot()->seriesData(plots->measuredStrokeSeries(0));
    ASSERT_GT(curve.size(), 10);
    EXPECT_NEAR(curve.front().x(), (travel[0].extension - a.thetaA0) * 180 / std::numbers::pi, 1e-9);
    EXPECT_NEAR(curve.back().x(), (travel[0].flexion - a.thetaA0) * 180 / std::numbers::pi, 1e-9);
    EXPECT_NEAR(curve.back().y(), evaluatePose(model->design().geometry, travel[0].flexion).cosPhi, 1e-12);
    EXPECT_TRUE(recordings->clearFromDesignButton()->isEnabled());
    EXPECT_FALSE(recordings->showOnDesignButton()->isEnabled()); // it is the one shown

    QTest::mouseClick(recordings->clearFromDesignButton(), Qt::LeftButton);
    EXPECT_EQ(recordings->heldIndex(), -1);
    EXPECT_TRUE(canvas->measuredStrokes().empty());
    EXPECT_FALSE(canvas->measuredStrokeItem(0)->isVisible());
    EXPECT_TRUE(plots->familyPlot()->seriesData(plots->measuredStrokeSeries(0)).isEmpty());
    // Closing the held recording lets it go too.
    QTest::mouseClick(recordings->showOnDesignButton(), Qt::LeftButton);
    ASSERT_FALSE(canvas->measuredStrokes().empty());

    // The suggestion: offered first (declined: nothing changes), then applied as one step.
    const std::vector<MotorCalibration> before = model->state().document.motors;
    const int steps = model->undoStack()->count();
    QString offered;
    bool accept = false;
    recordings->setConfirmation([&](const QString &, const QString &text) {
        offered = text;
        return accept;
    });
    ASSERT_TRUE(recordings->suggestCalibrationButton()->isEnabled());
    QTest::mouseClick(recordings->suggestCalibrationButton(), Qt::LeftButton);
    EXPECT_TRUE(offered.contains(QStringLiteral("step_ref %1").arg(travel[0].extensionStep))) << offered.toStdString();
    EXPECT_EQ(model->undoStack()->count(), steps);
    EXPECT_EQ(model->state().document.motors, before);
    accept = true;
    QTest::mouseClick(recordings->suggestCalibrationButton(), Qt::LeftButton);
    ASSERT_EQ(model->undoStack()->count(), steps + 1);
    const std::vector<MotorCalibration> &motors = model->state().document.motors;
    const auto motor1 = std::find_if(motors.begin(), motors.end(), [](const MotorCalibration &c) { return c.id == 1; });
    ASSERT_NE(motor1, motors.end());
    // Motor 1's measured extension now maps onto the open design's θ_A0; its soft limits hold
    // the measured travel.
    EXPECT_NEAR(motor1->stepToTheta(travel[0].extensionStep), a.stroke.thetaA0, 1e-12);
    EXPECT_TRUE(motor1->withinLimits(travel[0].flexionStep));
    const Result<AsBuiltReport> now = recordings->againstOpenDesign(0);
    ASSERT_TRUE(now);
    EXPECT_NEAR(now->motors[0].startOffset, travel[0].extension - a.stroke.thetaA0, 1e-12);
    model->undoStack()->undo();
    EXPECT_EQ(model->state().document.motors, before);

    recordings->closeCurrent();
    EXPECT_EQ(recordings->heldIndex(), -1);
    EXPECT_TRUE(canvas->measuredStrokes().empty());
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

// Zoomed in past the sample spacing most pixel columns hold no sample: the line joins the
// samples across them, and only a lost sample (NaN) leaves a gap.
TEST(RecordingPlot, SparseSamplesAreJoinedAcrossEmptyColumnsAndALostSampleBreaksTheLine)
{
    std::vector<double> time, values;
    for (int i = 0; i <= 10; ++i) {
        time.push_back(i * 0.1);
        values.push_back(i == 5 ? std::numeric_limits<double>::quiet_NaN() : 1.0);
    }
    RecordingPlot plot;
    plot.resize(800, 300);
    const QColor red(255, 0, 0);
    plot.setData({{QStringLiteral("s"), red, time, values}});
    const QImage image = plot.grab().toImage();
    std::vector<int> columns; // the pixel columns the line is drawn in
    for (int x = 0; x < image.width(); ++x)
        for (int y = 0; y < image.height(); ++y)
            if (image.pixelColor(x, y) == red) {
                columns.push_back(x);
                break;
            }
    ASSERT_GE(columns.size(), 2u);
    const int left = columns.front(), right = columns.back();
    // 11 samples on ~700 columns: joined, the line covers all of it but the lost sample's two
    // tenths (0.4 … 0.6 s).
    EXPECT_GT(double(columns.size()), 0.7 * (right - left)) << columns.size() << " columns of " << right - left;
    const int middle = (left + right) / 2;
    EXPECT_TRUE(std::none_of(columns.begin(), columns.end(), [middle](int x) { return std::abs(x - middle) <= 5; }))
        << "the lost sample at 0.5 s is a gap";
}

// 50 000 events over 10 s: one marker line per pixel column at most, texts that never overlap,
// and zoomed in each event has its own line again.
TEST(RecordingPlot, ManyEventsDrawOneLinePerPixelColumnAndTextsThatDoNotOverlap)
{
    std::vector<double> time, values;
    for (int i = 0; i <= 1000; ++i) {
        time.push_back(i * 0.01);
        values.push_back(std::sin(i * 0.01));
    }
    std::vector<RecordingPlot::Marker> markers;
    for (int i = 0; i < 50000; ++i)
        markers.push_back({i * 0.0002, QStringLiteral("goal 1 2465")});
    RecordingPlot plot;
    plot.resize(800, 300);
    plot.setData({{QStringLiteral("s"), Qt::black, time, values}}, markers);
    (void)plot.grab();
    EXPECT_GT(plot.markersDrawn(), 600);
    EXPECT_LE(plot.markersDrawn(), 800);
    const int textWidth = QFontMetrics(plot.font()).horizontalAdvance(QStringLiteral("goal 1 2465"));
    EXPECT_GE(plot.markerTextsDrawn(), 1);
    EXPECT_LE(plot.markerTextsDrawn(), 800 / textWidth + 1);
    plot.setView(1.0, 1.01); // 50 events 0.2 ms apart on 720 pixels
    (void)plot.grab();
    EXPECT_EQ(plot.markersDrawn(), 51);
}
