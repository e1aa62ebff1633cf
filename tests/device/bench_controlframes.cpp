// SPDX-License-Identifier: GPL-3.0-or-later
// bench_controlframes: how long the GUI thread's event-loop turns (each includes any repaint)
// take while the Control workspace logs the simulated hand at its default 500 Hz and plots it
// live, with the hand moving (Rock / Paper every 300 ms). Not a test; run by hand:
//   build/dev/tests/device/bench_controlframes [seconds]   (NO_MOTION=1: the hand stays still)
#include "control/controlworkspace.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QSettings>
#include <QTemporaryDir>
#include <QTimer>

#include <algorithm>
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

double percentile(std::vector<double> v, double p)
{
    if (v.empty())
        return 0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, size_t(p * double(v.size() - 1) + 0.5))];
}

} // namespace

int main(int argc, char **argv)
{
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QTemporaryDir settingsDir; // never the user's settings
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settingsDir.path());
    QApplication app(argc, argv);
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

    std::vector<double> turns; // ms between consecutive event-loop turns
    QElapsedTimer clock;
    qint64 last = 0;
    bool measuring = false;
    QTimer probe; // a zero-interval timer fires once per event-loop turn
    probe.setInterval(0);
    QObject::connect(&probe, &QTimer::timeout, [&] {
        const qint64 now = clock.nsecsElapsed();
        if (measuring)
            turns.push_back(double(now - last) / 1e6);
        last = now;
    });
    int paintsAtStart = 0;
    qsizetype pointsAtStart = 0;
    QTimer::singleShot(1000, [&] { // after the connection and the first scan
        if (qEnvironmentVariableIsEmpty("NO_MOTION"))
            motion.start(300);
        clock.start();
        last = 0;
        measuring = true;
        paintsAtStart = counter.paints;
        pointsAtStart = workspace.plotData(0).size();
        probe.start();
    });
    QTimer::singleShot(int(1000 + seconds * 1000), &app, &QApplication::quit);
    app.exec();

    std::printf("Control workspace, simulated hand, logger at its default rate with live plots, %.0f s:\n", seconds);
    std::printf("  connected: %s, plot points of motor 1: %lld (at start of measurement %lld)\n",
                workspace.isConnected() ? "yes" : "no", static_cast<long long>(workspace.plotData(0).size()),
                static_cast<long long>(pointsAtStart));
    std::printf("  event-loop turns: %zu, median %.3f ms, p95 %.3f ms, p99 %.3f ms, max %.3f ms\n", turns.size(),
                percentile(turns, 0.5), percentile(turns, 0.95), percentile(turns, 0.99),
                turns.empty() ? 0.0 : *std::max_element(turns.begin(), turns.end()));
    std::printf("  turns longer than 16 ms: %lld; paint events: %d (%.1f /s)\n",
                static_cast<long long>(std::count_if(turns.begin(), turns.end(), [](double t) { return t > 16; })),
                counter.paints - paintsAtStart, (counter.paints - paintsAtStart) / seconds);
    return 0;
}
