// SPDX-License-Identifier: GPL-3.0-or-later
// The Control and Play workspaces inside the main window: tabs, calibrations into the design
// file (undoable), the live twin on the canvas and the cos φ plot, exhibition mode.
#include "design/analysisplots.h"
#include "control/calibrationwizard.h"
#include "control/controlworkspace.h"
#include "control/servopanel.h"
#include "design/designcanvas.h"
#include "design/designmodel.h"
#include "shell/handworkspaces.h"
#include "design/designworkspace.h"
#include "shell/mainwindow.h"
#include "play/playworkspace.h"
#include "common/plotwidget.h"
#include "clickon.h"
#include "clirun.h"
#include "waitfor.h"

#include "dextra/bus/busmonitor.h"
#include "dextra/bus/handconnection.h"
#include "dextra/design/operatingpoint.h"
#include "dextra/play/handoutput.h"
#include "dextra/bus/transport.h"
#include "dextra/sim/simtransport.h"

#include <QApplication>
#include <QThread>
#include <QCheckBox>
#include <QComboBox>
#include <QFileInfo>
#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QMenuBar>
#include <QJsonArray>
#include <QMouseEvent>
#include <QPushButton>
#include <QSpinBox>
#include <QScrollArea>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <QWizard>

#include <gtest/gtest.h>

#include <atomic>

using namespace dextra;

namespace {
constexpr int kBound = 30000; // only reached when something is broken (ASan, a loaded machine)

/// The rows a recording holds so far, as flushed to its file (each begins with its time; the
/// header's lines begin with '#', the column line with a name).
int recordedRows(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return 0;
    int rows = 0;
    for (const QByteArray &line : f.readAll().split('\n'))
        rows += !line.isEmpty() && line.front() >= '0' && line.front() <= '9' ? 1 : 0;
    return rows;
}
} // namespace

class HandWorkspacesTest : public ::testing::Test
{
protected:
    void SetUp() override
    {
        window.design()->newDocument();
        hand = installHandWorkspaces(window);
        window.show();
    }
    MainWindow window;
    HandWorkspaces hand;
};

TEST_F(HandWorkspacesTest, AddsControlAndPlayTabs)
{
    ASSERT_EQ(window.workspaces()->count(), 3);
    auto *control = qobject_cast<QScrollArea *>(window.workspaces()->widget(1));
    auto *play = qobject_cast<QScrollArea *>(window.workspaces()->widget(2));
    ASSERT_TRUE(control && play);
    EXPECT_EQ(control->widget(), hand.control);
    EXPECT_EQ(play->widget(), hand.play);
    // Whatever the workspaces hold, the window still fits a 1366×768 laptop screen.
    EXPECT_LE(window.minimumSizeHint().width(), 1366);
}

TEST_F(HandWorkspacesTest, CalibrationsBecomeOneUndoableEditOfTheFile)
{
    const std::vector<MotorCalibration> before = window.design()->model()->state().document.motors;
    QList<MotorCalibration> calibrated{MotorCalibration::defaultFor(0), MotorCalibration::defaultFor(1)};
    calibrated[0].stepRef = 2100;
    calibrated[0].minStep = 1900;
    calibrated[1].thetaRef = 1.7;
    const int steps = window.design()->model()->undoStack()->count();
    Q_EMIT hand.control->calibrationsChanged(calibrated);
    const auto &motors = window.design()->model()->state().document.motors;
    ASSERT_EQ(motors.size(), 2u);
    EXPECT_EQ(motors[0].stepRef, 2100);
    EXPECT_EQ(motors[0].minStep, 1900);
    EXPECT_DOUBLE_EQ(motors[1].thetaRef, 1.7);
    EXPECT_EQ(window.design()->model()->undoStack()->count(), steps + 1);
    window.design()->model()->undoStack()->undo();
    EXPECT_EQ(window.design()->model()->state().document.motors, before);
}

TEST_F(HandWorkspacesTest, MeasuredMotorOneAngleIsTheLiveTwin)
{
    Q_EMIT hand.control->leverAngleMeasured(0, 1.7);
    ASSERT_TRUE(window.design()->canvas()->measuredAngle().has_value());
    EXPECT_DOUBLE_EQ(*window.design()->canvas()->measuredAngle(), 1.7);
    // The marker sits on the cos φ of that pose, at its offset from the shown start angle.
    PlotWidget *family = window.design()->plots()->familyPlot();
    QList<QPointF> marker;
    for (int i = 0; i < family->seriesCount(); ++i) {
        const QList<QPointF> data = family->seriesData(i);
        if (data.size() == 1)
            marker = data;
    }
    ASSERT_EQ(marker.size(), 1);
    EXPECT_NEAR(marker[0].y(), evaluatePose(window.design()->model()->design().geometry, 1.7).cosPhi, 1e-12);

    Q_EMIT hand.control->leverAngleMeasured(1, 2.0); // motor 2 is mirrored, not the design's lever
    EXPECT_DOUBLE_EQ(*window.design()->canvas()->measuredAngle(), 1.7);
    Q_EMIT hand.control->connectionChanged(false);
    EXPECT_FALSE(window.design()->canvas()->measuredAngle().has_value());
}

TEST_F(HandWorkspacesTest, SimulatedHandDrivesTheTwin)
{
    QSignalSpy measured(hand.control, &ControlWorkspace::leverAngleMeasured);
    hand.control->connectToHand(QStringLiteral("sim"));
    ASSERT_TRUE(measured.wait(kBound));
    ASSERT_TRUE(waitFor([&] { return window.design()->canvas()->measuredAngle().has_value(); }, kBound));
    EXPECT_TRUE(std::isfinite(*window.design()->canvas()->measuredAngle()));
    hand.control->disconnectFromHand();
}

TEST_F(HandWorkspacesTest, ARecordingCarriesTheOpenDesignAndItsCalibrations)
{
    // As `dextra-cli log --design` does: the CSV header holds the design file and the motors'
    // calibrations, here the window's open design with a calibration edited into it.
    QList<MotorCalibration> calibrated{MotorCalibration::defaultFor(0), MotorCalibration::defaultFor(1)};
    calibrated[0].minStep = 1900;
    Q_EMIT hand.control->calibrationsChanged(calibrated); // one edit of the file's motors
    DesignModel *model = window.design()->model();
    DesignState edited = model->state();
    edited.document.design.geometry.rA = 0.105; // not the built-in value
    model->apply(edited, QStringLiteral("longer lever"));
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("run.csv"));
    hand.control->setRecordPathProvider([path] { return path; });
    window.workspaces()->setCurrentIndex(1);
    QSignalSpy connection(hand.control, &ControlWorkspace::connectionChanged);
    hand.control->connectToHand(QStringLiteral("sim"));
    ASSERT_TRUE(connection.wait(kBound));
    auto *record = hand.control->findChild<QPushButton *>(QStringLiteral("record"));
    ASSERT_TRUE(record);
    ASSERT_TRUE(waitFor([&] { return record->isEnabled() && !hand.control->plotData(0).isEmpty(); }, kBound));
    QTest::mouseClick(record, Qt::LeftButton);
    ASSERT_TRUE(waitFor([&] { return recordedRows(path) > 0; }, kBound)); // recording: rows, not only the header
    QTest::mouseClick(record, Qt::LeftButton); // stop: the file is complete
    ASSERT_TRUE(waitFor([&] {
        QFile f(path);
        return f.open(QIODevice::ReadOnly) && f.readAll().contains("# stopped");
    }, kBound));
    hand.control->disconnectFromHand();
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    QByteArray designLine;
    QList<QByteArray> calibrationLines;
    for (const QByteArray &line : f.readAll().split('\n')) {
        if (line.startsWith("# design: "))
            designLine = line.mid(10);
        if (line.startsWith("# calibration "))
            calibrationLines << line;
    }
    ASSERT_FALSE(designLine.isEmpty());
    EXPECT_NE(designLine, "none");
    const DesignDocument &open = window.design()->model()->state().document;
    auto logged = parseDesignDocument(designLine);
    ASSERT_TRUE(logged) << designLine.toStdString();
    EXPECT_DOUBLE_EQ(logged->design.geometry.rA, 0.105);
    EXPECT_DOUBLE_EQ(logged->design.geometry.rA, open.design.geometry.rA);
    ASSERT_EQ(logged->motors.size(), 2u);
    EXPECT_EQ(logged->motors[0].minStep, 1900);
    ASSERT_EQ(calibrationLines.size(), 2);
    EXPECT_TRUE(calibrationLines[0].contains("id=1 step_ref=")) << calibrationLines[0].toStdString(); // not "(default)"
    EXPECT_TRUE(calibrationLines[0].contains("min_step=1900")) << calibrationLines[0].toStdString();
}

TEST_F(HandWorkspacesTest, ExhibitionModeHidesTheChrome)
{
    window.workspaces()->setCurrentWidget(hand.play);
    hand.play->setExhibitionMode(true);
    EXPECT_FALSE(window.menuBar()->isVisible());
    hand.play->setExhibitionMode(false);
    EXPECT_TRUE(window.menuBar()->isVisible());
}

TEST_F(HandWorkspacesTest, AStartAngleDraggedOffTheOptimumIsWhereEveryUserPutsTheMotors)
{
    // The designer Ctrl-drags the lever tip: only the start angle changes, off the optimum.
    DesignCanvas *canvas = window.design()->canvas();
    DesignModel *model = window.design()->model();
    const QPoint from = canvas->handleViewPos(DesignCanvas::Handle::LeverTip);
    const QPoint to = from + QPoint(-30, 8);
    QTest::mousePress(canvas->viewport(), Qt::LeftButton, Qt::ControlModifier, from);
    for (int i = 1; i <= 5; ++i) {
        QMouseEvent move(QEvent::MouseMove, QPointF(from + (to - from) * i / 5), QPointF(canvas->viewport()->mapToGlobal(from)),
                         Qt::NoButton, Qt::LeftButton, Qt::ControlModifier);
        QApplication::sendEvent(canvas->viewport(), &move);
    }
    QTest::mouseRelease(canvas->viewport(), Qt::LeftButton, Qt::ControlModifier, to);
    ASSERT_TRUE(model->state().document.thetaA0.has_value());
    const DesignDocument doc = model->state().document;
    const auto op = operatingPoint(doc);
    ASSERT_TRUE(op) << op.errorString().toStdString();
    DesignDocument atOptimum = doc;
    atOptimum.thetaA0.reset();
    const auto optimum = operatingPoint(atOptimum);
    ASSERT_TRUE(optimum);
    ASSERT_NE(op->poses[0].extension, optimum->poses[0].extension) << "the drag moved the start angle";

    // Control: each motor's Extension and Flexion go to the operating point's poses.
    for (int m = 0; m < 2; ++m) {
        EXPECT_EQ(hand.control->servoPanel(m)->extensionStep(), op->poses[std::size_t(m)].extension) << m;
        EXPECT_EQ(hand.control->servoPanel(m)->flexionStep(), op->poses[std::size_t(m)].flexion) << m;
    }

    // The firmware header exports them.
    QTemporaryDir dir;
    const QString header = dir.filePath(QStringLiteral("positions.h"));
    ASSERT_TRUE(window.design()->exportFirmwareHeader(header));
    QFile h(header);
    ASSERT_TRUE(h.open(QIODevice::ReadOnly));
    const QByteArray headerText = h.readAll();
    for (int m = 0; m < 2; ++m) {
        const QByteArray motor = "#define DEXTRA_MOTOR" + QByteArray::number(m + 1);
        EXPECT_TRUE(headerText.contains(motor + "_EXTENSION " + QByteArray::number(op->poses[std::size_t(m)].extension) + '\n'));
        EXPECT_TRUE(headerText.contains(motor + "_FLEXION " + QByteArray::number(op->poses[std::size_t(m)].flexion) + '\n'));
    }

    // Play throws them, on the one link: the goals its request writes are the poses of the hand's symbol.
    const std::shared_ptr<BusMonitor> monitor = hand.connection->startMonitor();
    ASSERT_TRUE(hand.play->setOutputSelection(QStringLiteral("sim"), QStringLiteral("sim")));
    hand.play->findChild<QSpinBox *>(QStringLiteral("holdOff"))->setValue(0);
    hand.play->connectOutput();
    ASSERT_TRUE(waitFor([&] { return hand.play->session().outputState() == play::OutputState::Connected; }, kBound));
    window.workspaces()->setCurrentIndex(2);
    hand.play->setFocus();
    QTest::keyClick(hand.play, Qt::Key_S);
    ASSERT_TRUE(waitFor([&] { return !hand.play->session().latencies().empty(); }, kBound));
    const play::ThrowLatency &thrown = hand.play->session().latencies().front();
    ASSERT_TRUE(thrown.sent) << thrown.error.toStdString();
    QStringList expected;
    for (const GoalCommand &g : play::goalsFor(*op, thrown.hand))
        expected << QStringLiteral("goal_position=%1").arg(g.step);
    bool written = false;
    for (const BusFrame &f : monitor->framesAfter(0))
        if (f.source == QLatin1String("play") && f.decoded.contains(expected[0]) && f.decoded.contains(expected[1]))
            written = true;
    EXPECT_TRUE(written) << expected.join(QLatin1Char(' ')).toStdString();
    hand.play->disconnectOutput();

    // dextra-cli play --design FILE: the file carries the start angle, and the kiosk the same poses.
    const QString file = dir.filePath(QStringLiteral("dragged.json"));
    ASSERT_TRUE(window.design()->saveTo(file));
    const test::CliRun cli = test::runCli({QStringLiteral("play"), QStringLiteral("--design"), file, QStringLiteral("--input"),
                                           QStringLiteral("keys"), QStringLiteral("--output"), QStringLiteral("sim")},
                                          QByteArray(""));
    ASSERT_EQ(cli.exitCode, 0) << cli.err.toStdString();
    const QJsonArray motors = cli.json().value(QStringLiteral("positions")).toObject().value(QStringLiteral("motors")).toArray();
    ASSERT_EQ(motors.size(), 2);
    for (int m = 0; m < 2; ++m) {
        EXPECT_EQ(motors[m].toObject().value(QStringLiteral("extension")).toInt(), op->poses[std::size_t(m)].extension) << m;
        EXPECT_EQ(motors[m].toObject().value(QStringLiteral("flexion")).toInt(), op->poses[std::size_t(m)].flexion) << m;
    }
}

TEST(FirstStart, FitsA1280x800ScreenWithTheImportantPartsInSight)
{
    MainWindow window;
    window.design()->newDocument();
    const HandWorkspaces hand = installHandWorkspaces(window);
    ASSERT_TRUE(hand.control && hand.play);
    const QRect screen(0, 0, 1280, 800);
    window.fitToScreen(screen);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    QApplication::processEvents();
    EXPECT_LE(window.width(), screen.width());
    EXPECT_LE(window.height(), screen.height());
    EXPECT_TRUE(screen.contains(window.geometry())) << "the whole window is on the screen";

    // Sits inside the window's client area, not cut off (and, in a scrolled page, not scrolled away).
    const auto inSight = [&window](QWidget *w) {
        if (!w || !w->isVisible())
            return false;
        const QRect inWindow(w->mapTo(&window, QPoint(0, 0)), w->size());
        if (!window.rect().contains(inWindow)) {
            ADD_FAILURE() << w->objectName().toStdString() << " at " << inWindow.x() << "," << inWindow.y() << " "
                          << inWindow.width() << "x" << inWindow.height() << " outside the window "
                          << window.width() << "x" << window.height();
            return false;
        }
        for (QWidget *p = w->parentWidget(); p; p = p->parentWidget()) {
            if (auto *area = qobject_cast<QScrollArea *>(p)) {
                // In the scrolled page: within the part shown now; pinned beside it: within the area.
                QWidget *frame = area->viewport()->isAncestorOf(w) ? area->viewport() : static_cast<QWidget *>(area);
                const QRect inFrame(w->mapTo(frame, QPoint(0, 0)), w->size());
                return frame->rect().contains(inFrame) && !w->size().isEmpty();
            }
        }
        return true;
    };
    auto *parameters = window.findChild<QDockWidget *>(QStringLiteral("parametersDock"));
    ASSERT_TRUE(parameters);
    EXPECT_TRUE(inSight(parameters));
    EXPECT_GE(parameters->width(), parameters->widget()->minimumWidth());

    window.workspaces()->setCurrentIndex(1);
    QApplication::processEvents();
    EXPECT_TRUE(inSight(window.workspaces()->widget(1)->findChild<QLabel *>(QStringLiteral("status"))))
        << "the Control status line";
    window.workspaces()->setCurrentIndex(2);
    QApplication::processEvents();
    EXPECT_TRUE(inSight(window.workspaces()->widget(2)->findChild<QLabel *>(QStringLiteral("latencySummary"))))
        << "Play's latency summary";
}


namespace {

/// Bus writes made on the GUI thread, as the transports' write hook saw them.
std::atomic<int> g_busWritesOnTheGuiThread{0};

void countGuiThreadWrites()
{
    if (QThread::currentThread() == QCoreApplication::instance()->thread())
        ++g_busWritesOnTheGuiThread;
}

/// Installs the check for one test: no bus transaction may run on the GUI thread, whatever
/// the workspace (a blocking sync read there freezes the window for its timeout).
class NoBusCallOnTheGuiThread
{
public:
    NoBusCallOnTheGuiThread()
    {
        g_busWritesOnTheGuiThread = 0;
        setTransportWriteHook(&countGuiThreadWrites);
    }
    ~NoBusCallOnTheGuiThread() { setTransportWriteHook(nullptr); }
    int writes() const { return g_busWritesOnTheGuiThread; }
};

} // namespace

TEST(NoBusCallOnTheGuiThread, TheCheckCountsAWriteMadeHere)
{
    // The check can fail: a transport written on this (the GUI) thread is counted.
    NoBusCallOnTheGuiThread check;
    SimTransport sim;
    ASSERT_TRUE(sim.open());
    ASSERT_TRUE(sim.write(QByteArray::fromHex("FFFF010201FB")));
    EXPECT_EQ(check.writes(), 1);
}

TEST_F(HandWorkspacesTest, OneConnectionLogsThrowsCalibratesAndWatchesTheTwinWithoutReconnecting)
{
    const NoBusCallOnTheGuiThread check;
    ASSERT_TRUE(hand.connection);
    auto *linkState = child<QLabel>(&window, "handLink");
    auto *linkButton = child<QPushButton>(&window, "handLinkButton");
    ASSERT_TRUE(linkState && linkButton);
    EXPECT_TRUE(linkState->text().contains(QStringLiteral("not connected")));

    // Connect once, from the status bar (the port chosen in Control: the simulated hand).
    auto *port = child<QComboBox>(hand.control, "port");
    ASSERT_TRUE(port);
    port->setCurrentIndex(port->findData(QStringLiteral("sim")));
    click(linkButton);
    ASSERT_TRUE(waitFor([&] { return hand.connection->isConnected(); }, kBound));
    EXPECT_TRUE(linkState->text().contains(QStringLiteral("(sim)"))) << linkState->text().toStdString();
    EXPECT_EQ(linkButton->text(), MainWindow::tr("Disconnect"));

    // Log: record a CSV in the Control workspace.
    window.workspaces()->setCurrentIndex(1);
    QTemporaryDir dir;
    const QString csv = dir.filePath(QStringLiteral("shared.csv"));
    hand.control->setRecordPathProvider([csv] { return csv; });
    auto *record = child<QPushButton>(hand.control, "record");
    ASSERT_TRUE(waitFor([&] { return record->isEnabled() && !hand.control->plotData(0).isEmpty(); }, kBound));
    click(record);
    ASSERT_TRUE(waitFor([&] { return QFileInfo(csv).size() > 0; }, kBound));

    // Throw: Play on the same link, keys pressed in the Play workspace.
    window.workspaces()->setCurrentIndex(2);
    click(child<QPushButton>(hand.play, "connect"));
    ASSERT_TRUE(waitFor([&] { return hand.play->session().outputState() == play::OutputState::Connected; }, kBound));
    EXPECT_EQ(hand.play->session().output()->kind(), QStringLiteral("sim"));
    hand.play->setFocus();
    int arrived = 0;
    for (Qt::Key key : {Qt::Key_R, Qt::Key_P, Qt::Key_S}) {
        const std::size_t before = hand.play->session().latencies().size();
        QTest::keyClick(hand.play, key);
        ASSERT_TRUE(waitFor([&] { return hand.play->session().latencies().size() > before; }, kBound));
        const play::ThrowLatency &l = hand.play->session().latencies().back();
        EXPECT_TRUE(l.sent) << l.error.toStdString();
        arrived += l.toArrival ? 1 : 0;
    }
    EXPECT_GE(arrived, 2); // a throw may be "no motion" when the pose was already held

    // Calibrate: the wizard's record page for motor 1, on the same link.
    window.workspaces()->setCurrentIndex(1);
    click(child<QPushButton>(hand.control, "openCalibrationWizard"));
    CalibrationWizard *wiz = hand.control->calibrationWizard();
    ASSERT_TRUE(wiz);
    ASSERT_TRUE(QTest::qWaitForWindowExposed(wiz));
    click(child(wiz->currentPage(), "skipIds"));
    click(wiz->button(QWizard::NextButton));
    click(child(wiz->currentPage(), "skipMidpoint"));
    click(wiz->button(QWizard::NextButton));
    QWidget *page = wiz->currentPage();
    ASSERT_EQ(page->objectName(), QStringLiteral("recordPage1"));
    ASSERT_TRUE(waitFor([&] { return wiz->presentPosition(0) >= 0; }, kBound));
    click(child(page, "torque"));
    // The bus has switched torque on: a request queued behind the wizard's, at its priority,
    // runs once that one is done.
    std::atomic<bool> torqueDone{false};
    hand.connection->submit(BusPriority::Wizard, [&torqueDone](BusSession &) { torqueDone = true; });
    ASSERT_TRUE(waitFor([&] { return torqueDone.load(); }, kBound));
    click(child(page, "recordExtension"));
    const int extension = wiz->recordedExtension(0);
    click(child(page, "jog+100"));
    ASSERT_TRUE(waitFor([&] { return wiz->presentPosition(0) >= extension + 90; }, kBound));
    click(child(page, "recordFlexion"));
    EXPECT_GE(wiz->recordedFlexion(0), extension + 90);
    wiz->close();

    // The twin follows motor 1 in the Design workspace.
    window.workspaces()->setCurrentIndex(0);
    ASSERT_TRUE(waitFor([&] { return window.design()->canvas()->measuredAngle().has_value(); }, kBound));
    EXPECT_TRUE(std::isfinite(*window.design()->canvas()->measuredAngle()));

    // All of it on the one link, opened once; the recording went on throughout: hundreds of
    // rows at 500 Hz (flushed every 50 ms), however fast the steps above went by.
    EXPECT_TRUE(hand.connection->isConnected());
    EXPECT_EQ(hand.connection->connectCount(), 1);
    EXPECT_TRUE(waitFor([&] { return recordedRows(csv) > 200; }, kBound)) << recordedRows(csv) << " rows";
    window.workspaces()->setCurrentIndex(1);
    click(record); // stop
    ASSERT_TRUE(waitFor([&] {
        QFile f(csv);
        return f.open(QIODevice::ReadOnly) && f.readAll().contains("# stopped");
    }, kBound));
    QFile f(csv);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray text = f.readAll();
    EXPECT_GT(text.count('\n'), 200); // hundreds of rows at 500 Hz over the throws and the wizard
    EXPECT_TRUE(text.contains("goal 1 ")); // the throws' and the jog's goals are events in the log

    // Disconnect once, from the status bar: every workspace sees it.
    click(linkButton);
    ASSERT_TRUE(waitFor([&] { return !hand.connection->isConnected(); }, kBound));
    EXPECT_TRUE(linkState->text().contains(QStringLiteral("not connected")));
    EXPECT_FALSE(hand.control->isConnected());
    EXPECT_EQ(check.writes(), 0) << "bus transactions ran on the GUI thread";
}
