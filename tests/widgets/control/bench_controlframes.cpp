// SPDX-License-Identifier: GPL-3.0-or-later
// bench_controlframes: how long the GUI thread's event loop is kept busy (turns, repaints;
// at most 16 ms for smooth frames) while the Control workspace logs the simulated hand at its
// default 500 Hz and plots it live, the hand moving (Rock / Paper every 300 ms). Not a test:
//   build/dev/tests/widgets/bench_controlframes [seconds]   (NO_MOTION=1: the hand stays still)
#include "guienvironment.h"
#include "percentile.h"
#include "control/controlworkspace.h"
#include "control/servopanel.h"

#include <QApplication>
#include <QCheckBox>
#include <QElapsedTimer>
#include <QThread>
#include <QTimer>

#include <algorithm>
#include <numeric>
#include <ctime>
#include <sys/resource.h>
#include <cstdio>
#include <vector>

namespace {

/// Counts paint events of every widget below the workspace.
class PaintCounter : public QObject
{
public:
    int paints = 0;
    bool eventFilter(QObject *, QEvent *e) override
    {
        paints += e->type() == QEvent::Paint ? 1 : 0;
        return false;
    }
};

/// CPU time of the calling thread, ns: a long turn with little CPU time was spent waiting
/// for a core (other processes), not in our code.
qint64 threadCpuNs()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return qint64(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

/// Times every event delivered on the GUI thread and keeps the ones over 8 ms: what the
/// thread was busy with when a gap was long (e.g. "Timer to QTimer" = a plot refresh).
class TimingApp : public QApplication
{
public:
    using QApplication::QApplication;
    bool notify(QObject *receiver, QEvent *e) override
    {
        if (QThread::currentThread() != thread()) // the bus thread's events are not frames
            return QApplication::notify(receiver, e);
        const bool outermost = depth++ == 0 && measuring; // nested deliveries count in their parent
        QElapsedTimer t;
        t.start();
        const int type = e->type();
        const bool r = QApplication::notify(receiver, e);
        --depth;
        if (const double ms = double(t.nsecsElapsed()) / 1e6; outermost && ms > threshold)
            slow.push_back(QStringLiteral("%1 ms: event %2 to %3").arg(ms, 0, 'f', 1).arg(type).arg(QLatin1String(receiver->metaObject()->className())));
        return r;
    }
    bool measuring = false;
    double threshold = qEnvironmentVariableIsSet("SLOW_MS") ? qEnvironmentVariable("SLOW_MS").toDouble() : 8.0;
    int depth = 0;
    QStringList slow;
};

} // namespace

int main(int argc, char **argv)
{
    const ThrowAwayGuiEnvironment environment;
    TimingApp app(argc, argv);
    const double seconds = argc > 1 ? std::max(1.0, QString::fromLocal8Bit(argv[1]).toDouble()) : 10.0;

    dextra::ControlWorkspace workspace;
    workspace.resize(1400, 900);
    workspace.show();
    PaintCounter counter;
    for (QWidget *w : workspace.findChildren<QWidget *>())
        w->installEventFilter(&counter);
    workspace.connectToHand(QStringLiteral("sim"));

    QTimer motion; // keep the plot busy: the hand throws rock and paper in turn
    bool rock = false;
    QObject::connect(&motion, &QTimer::timeout, &workspace, [&] {
        rock = !rock;
        rock ? workspace.rock() : workspace.paper();
    });

    // ms between consecutive event-loop turns, and the GUI thread's CPU time in each. Both
    // allocated and touched before measuring: growing a vector of millions of turns while
    // measuring stalled the loop itself (24, 48, 96 ms at each doubling, page faults on this VM).
    const std::size_t capacity = std::size_t(seconds * 2000);
    std::vector<double> turns(capacity);
    std::vector<double> turnCpu(capacity);
    std::vector<double> turnSys(capacity);
    std::vector<long> turnFaults(capacity);
    rusage lastUsage{};
    std::size_t count = 0;
    QElapsedTimer clock;
    qint64 last = 0;
    qint64 lastCpu = 0;
    bool measuring = false;
    // A 1 ms timer: the gap between two firings is how long the event loop could not run it
    // (a turn's work, a repaint, or waiting for a core). Not a zero-interval timer: that would
    // keep the GUI thread 100 % busy and compete with the bus thread it measures.
    QTimer probe;
    probe.setTimerType(Qt::PreciseTimer);
    probe.setInterval(1);
    QObject::connect(&probe, &QTimer::timeout, [&] {
        const qint64 now = clock.nsecsElapsed();
        const qint64 cpu = threadCpuNs();
        rusage usage{};
        getrusage(RUSAGE_THREAD, &usage);
        if (measuring && count < capacity) {
            turns[count] = double(now - last) / 1e6;
            turnCpu[count] = double(cpu - lastCpu) / 1e6;
            turnSys[count] = (double(usage.ru_stime.tv_sec - lastUsage.ru_stime.tv_sec) * 1e3
                              + double(usage.ru_stime.tv_usec - lastUsage.ru_stime.tv_usec) / 1e3);
            turnFaults[count] = (usage.ru_minflt - lastUsage.ru_minflt) + (usage.ru_majflt - lastUsage.ru_majflt);
            ++count;
        }
        last = now;
        lastCpu = cpu;
        lastUsage = usage;
    });
    int paintsAtStart = 0;
    qsizetype pointsAtStart = 0;
    QTimer::singleShot(1000, [&] { // after the connection and the first scan
        if (qEnvironmentVariableIsEmpty("NO_MOTION")) {
            for (int motor = 0; motor < 2; ++motor) // a gesture moves a servo only with torque on
                workspace.servoPanel(motor)->findChild<QCheckBox *>(QStringLiteral("torque"))->click();
            motion.start(300);
        }
        clock.start();
        last = 0;
        lastCpu = threadCpuNs();
        measuring = true;
        app.measuring = true;
        paintsAtStart = counter.paints;
        pointsAtStart = workspace.plotData(0).size();
        probe.start();
    });
    QTimer::singleShot(int(1000 + seconds * 1000), &app, &QApplication::quit);
    app.exec();
    app.measuring = false;
    turns.resize(count);
    turnCpu.resize(count);
    turnSys.resize(count);
    turnFaults.resize(count);

    std::printf("Control workspace, simulated hand, logger at its default rate with live plots, %.0f s:\n", seconds);
    std::printf("  connected: %s, plot points of motor 1: %lld (at start of measurement %lld)\n",
                workspace.isConnected() ? "yes" : "no", static_cast<long long>(workspace.plotData(0).size()),
                static_cast<long long>(pointsAtStart));
    std::printf("  gaps between 1 ms probe firings: %zu, median %.3f ms, p95 %.3f ms, p99 %.3f ms, max %.3f ms\n", turns.size(),
                percentile(turns, 0.5), percentile(turns, 0.95), percentile(turns, 0.99),
                turns.empty() ? 0.0 : *std::max_element(turns.begin(), turns.end()));
    std::printf("  gaps longer than 16 ms: %lld; paint events: %d (%.1f /s)\n",
                static_cast<long long>(std::count_if(turns.begin(), turns.end(), [](double t) { return t > 16; })),
                counter.paints - paintsAtStart, (counter.paints - paintsAtStart) / seconds);
    std::vector<double> turnUser(turns.size());
    for (std::size_t i = 0; i < turns.size(); ++i)
        turnUser[i] = std::max(0.0, turnCpu[i] - turnSys[i]);
    std::printf("  GUI-thread CPU per gap: median %.3f ms, max %.3f ms; gaps with > 16 ms of CPU: %lld\n",
                percentile(turnCpu, 0.5), turnCpu.empty() ? 0.0 : *std::max_element(turnCpu.begin(), turnCpu.end()),
                static_cast<long long>(std::count_if(turnCpu.begin(), turnCpu.end(), [](double t) { return t > 16; })));
    std::printf("  of it in user space (our code and Qt's): max %.3f ms; gaps with > 16 ms: %lld\n",
                turnUser.empty() ? 0.0 : *std::max_element(turnUser.begin(), turnUser.end()),
                static_cast<long long>(std::count_if(turnUser.begin(), turnUser.end(), [](double t) { return t > 16; })));
    for (const QString &e : app.slow)
        std::printf("    slow: %s\n", qPrintable(e));
    for (std::size_t i = 0; i < turns.size(); ++i)
        if (turns[i] > 16)
            std::printf("    long gap at %.2f s: %.1f ms wall, %.1f ms CPU (%.1f ms in the kernel, %ld page faults)\n",
                        std::accumulate(turns.begin(), turns.begin() + std::ptrdiff_t(i), 0.0) / 1e3, turns[i], turnCpu[i],
                        turnSys[i], turnFaults[i]);
    return 0;
}
