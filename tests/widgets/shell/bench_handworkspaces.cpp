// SPDX-License-Identifier: GPL-3.0-or-later
// bench_handworkspaces: the whole window on its one link to dextra-sim over a pty, as a user
// runs it: Control records a log at 1 kHz, Play throws every 300 ms through the same link and
// the bus monitor records every frame, for S seconds. Not a test:
//   QT_QPA_PLATFORM=offscreen build/dev/tests/widgets/bench_handworkspaces [seconds] [monitor|live|play]
// (NO_MONITOR=1: the bus monitor stays off, to see what it costs; SIM_FIFO=1: dextra-sim runs
// under SCHED_FIFO, as servos that do not share the host's two cores with the window would)
// The last argument is what is in front: Control's bus monitor tab (default), its live plot, or
// the Play workspace. Prints the log's rows and lost samples (read back from the CSV it wrote),
// Play's prediction → command latencies, and how long the GUI thread's event loop was kept busy
// (gaps between the firings of a 1 ms probe timer: a frame cannot come sooner).
#include "guienvironment.h"
#include "percentile.h"
#include "control/busmonitorpanel.h"
#include "control/controlworkspace.h"
#include "design/designworkspace.h"
#include "play/playworkspace.h"
#include "shell/handworkspaces.h"
#include "shell/mainwindow.h"
#include "simprocess.h"

#include "dextra/bus/handconnection.h"
#include "dextra/recording/recording.h"

#include <QApplication>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QKeyEvent>
#include <QPushButton>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTimer>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

#include <sched.h>

using namespace dextra;

namespace {

/// Runs the event loop until `done` or `seconds` have passed; false on the timeout.
bool waitUntil(const std::function<bool()> &done, double seconds)
{
    QElapsedTimer t;
    t.start();
    while (!done()) {
        if (t.nsecsElapsed() * 1e-9 > seconds)
            return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
    }
    return true;
}

int fail(const char *what)
{
    std::fprintf(stderr, "bench_handworkspaces: %s\n", what);
    return 1;
}

} // namespace

int main(int argc, char **argv)
{
    const ThrowAwayGuiEnvironment environment;
    QApplication app(argc, argv);
    const double seconds = argc > 1 ? std::max(1.0, QString::fromLocal8Bit(argv[1]).toDouble()) : 30.0;
    const QString front = argc > 2 ? QString::fromLocal8Bit(argv[2]) : QStringLiteral("monitor");
    constexpr double rate = 1000;

    SimProcess sim;
    if (sim.path().isEmpty())
        return fail("dextra-sim did not start");
    if (!qEnvironmentVariableIsEmpty("SIM_FIFO")) {
        sched_param p{};
        p.sched_priority = 10;
        if (sched_setscheduler(pid_t(sim.process().processId()), SCHED_FIFO, &p) != 0)
            return fail("SIM_FIFO: dextra-sim cannot run under SCHED_FIFO (needs CAP_SYS_NICE)");
    }

    MainWindow window;
    window.design()->newDocument();
    const HandWorkspaces hand = installHandWorkspaces(window);
    window.resize(1600, 1000);
    window.show();
    window.workspaces()->setCurrentIndex(1);

    // The logger's rate applies when polling starts: set before the link comes up.
    hand.control->findChild<QDoubleSpinBox *>(QStringLiteral("logRate"))->setValue(rate);
    hand.control->connectToHand(sim.path());
    if (!waitUntil([&] { return hand.connection->isConnected() && !hand.control->plotData(0).isEmpty(); }, 20))
        return fail("the simulated hand did not connect");

    // The bus monitor on, recording every frame (NO_MONITOR=1: off, to compare).
    BusMonitorPanel *monitor = hand.control->busMonitorPanel();
    if (qEnvironmentVariableIsEmpty("NO_MONITOR"))
        monitor->findChild<QCheckBox *>(QStringLiteral("monitorOn"))->click();

    // Play on the same link.
    hand.play->findChild<QPushButton *>(QStringLiteral("connect"))->click();
    if (!waitUntil([&] { return hand.play->session().outputState() == play::OutputState::Connected; }, 20))
        return fail("Play did not connect to the hand");

    // Record the log.
    QTemporaryDir logDir;
    const QString csv = logDir.filePath(QStringLiteral("bench.csv"));
    hand.control->setRecordPathProvider([csv] { return csv; });
    auto *record = hand.control->findChild<QPushButton *>(QStringLiteral("record"));
    if (!waitUntil([&] { return record->isEnabled(); }, 20))
        return fail("recording cannot start");
    record->click();
    if (!waitUntil([&] { return QFileInfo(csv).size() > 0; }, 20))
        return fail("the log was not written");

    // What is in front while it runs.
    if (front == QLatin1String("play")) {
        window.workspaces()->setCurrentWidget(hand.play);
    } else {
        auto *tabs = hand.control->findChild<QTabWidget *>();
        QWidget *page = front == QLatin1String("live") ? hand.control->findChild<QWidget *>(QStringLiteral("livePlot"))
                                                       : static_cast<QWidget *>(monitor);
        for (QTabWidget *t : hand.control->findChildren<QTabWidget *>())
            if (t->indexOf(page) >= 0)
                tabs = t;
        tabs->setCurrentWidget(page);
    }

    // Play: a human throw every 300 ms, rock and paper in turn, as key presses. Of each
    // throw's prediction → command, the part from the command's submission to the bus thread
    // to its goals written (the rest is the GUI thread's, from the key to the submission).
    const std::size_t latenciesBefore = hand.play->session().latencies().size();
    std::vector<double> onBus;
    QObject::connect(&hand.play->session(), &play::PlaySession::latencyMeasured, [&](const play::ThrowLatency &l) {
        if (l.sent && hand.play->session().output())
            if (const std::optional<double> d = hand.play->session().output()->commandDelay())
                onBus.push_back(*d);
    });
    QTimer thrower;
    bool rock = false;
    QObject::connect(&thrower, &QTimer::timeout, [&] {
        rock = !rock;
        const QString key = rock ? QStringLiteral("r") : QStringLiteral("p");
        QKeyEvent press(QEvent::KeyPress, rock ? Qt::Key_R : Qt::Key_P, Qt::NoModifier, key);
        QApplication::sendEvent(hand.play, &press);
    });

    // The probe: gaps between its firings. Preallocated: growing a vector while measuring
    // stalls the loop itself.
    std::vector<double> gaps(std::size_t(seconds * 1100));
    std::size_t count = 0;
    QElapsedTimer clock;
    qint64 last = 0;
    QTimer probe;
    probe.setTimerType(Qt::PreciseTimer);
    probe.setInterval(1);
    QObject::connect(&probe, &QTimer::timeout, [&] {
        const qint64 now = clock.nsecsElapsed();
        if (count < gaps.size())
            gaps[count++] = double(now - last) * 1e-6;
        last = now;
    });
    clock.start();
    thrower.start(300);
    probe.start();
    QEventLoop loop;
    QTimer::singleShot(int(seconds * 1000), &loop, &QEventLoop::quit);
    loop.exec();
    probe.stop();
    thrower.stop();
    gaps.resize(count);

    record->click(); // stop
    if (!waitUntil([&] {
            QFile f(csv);
            return f.open(QIODevice::ReadOnly) && f.size() > 0 && (f.seek(f.size() - std::min<qint64>(f.size(), 4096)), f.readAll().contains("# stopped"));
        }, 30))
        return fail("the log did not end");
    const bool connectedThroughout = hand.connection->isConnected() && hand.connection->connectCount() == 1;

    const Result<Recording> log = readRecording(csv);
    if (!log)
        return fail(qPrintable(log.errorString()));
    std::size_t samples = 0, lost = 0;
    for (const LoggedServo &s : log->servos) {
        const ColumnValues &ok = log->columns[std::size_t(s.ok)].values;
        samples += ok.size();
        lost += std::size_t(std::count(ok.begin(), ok.end(), 0.0));
    }
    const double span = log->rows > 1 ? log->time().back() - log->time().front() : 0.0;
    const double ticks = span * rate + 1;
    std::vector<double> toCommand;
    int throws = 0, sent = 0, arrived = 0;
    const auto &latencies = hand.play->session().latencies();
    for (std::size_t i = latenciesBefore; i < latencies.size(); ++i) {
        ++throws;
        if (!latencies[i].sent)
            continue;
        ++sent;
        toCommand.push_back(latencies[i].toCommand);
        arrived += latencies[i].toArrival ? 1 : 0;
    }

    std::printf("the window on one link to dextra-sim (pty, 1 Mbaud%s%s), %.0f s, in front: %s; one connection throughout: %s\n",
                qEnvironmentVariableIsEmpty("SIM_FIFO") ? "" : ", the simulator under SCHED_FIFO",
                qEnvironmentVariableIsEmpty("NO_MONITOR") ? "" : ", no monitor", seconds, qPrintable(front),
                connectedThroughout ? "yes" : "no");
    std::printf("  log at %.0f Hz: %zu rows over %.1f s (%.1f Hz, %.3f %% of the ticks), %zu of %zu samples lost; "
                "kept %.3f %% of the %.0f samples the ticks asked for\n",
                rate, log->rows, span, span > 0 ? double(log->rows - 1) / span : 0.0, 100.0 * double(log->rows) / ticks,
                lost, samples, 100.0 * double(samples - lost) / (ticks * double(log->servos.size())),
                ticks * double(log->servos.size()));
    if (const BusMonitor *m = monitor->monitor())
        std::printf("  bus monitor: %llu frames seen, %llu dropped from its ring\n", (unsigned long long)m->seen(),
                    (unsigned long long)m->dropped());
    std::printf("  Play: %d throws, %d sent, %d arrived; prediction -> command p50 %.3f ms, p95 %.3f ms, p99 %.3f ms, "
                "max %.3f ms\n",
                throws, sent, arrived, percentile(toCommand, 0.5) * 1e3, percentile(toCommand, 0.95) * 1e3,
                percentile(toCommand, 0.99) * 1e3, percentile(toCommand, 1.0) * 1e3);
    std::printf("  of it from the submission to the goals written (the bus thread): p50 %.3f ms, p95 %.3f ms, max %.3f ms\n",
                percentile(onBus, 0.5) * 1e3, percentile(onBus, 0.95) * 1e3, percentile(onBus, 1.0) * 1e3);
    std::printf("  GUI: %zu gaps between 1 ms probe firings, median %.2f ms, p99 %.2f ms, p99.9 %.2f ms, max %.1f ms; "
                "%lld over 16 ms\n",
                gaps.size(), percentile(gaps, 0.5), percentile(gaps, 0.99), percentile(gaps, 0.999),
                percentile(gaps, 1.0), static_cast<long long>(std::count_if(gaps.begin(), gaps.end(), [](double g) { return g > 16; })));
    return 0;
}
