// SPDX-License-Identifier: GPL-3.0-or-later
// Benchmarks of the Design workspace (not a ctest):
//  1. parameter change → canvas and plots repainted: median ≤ 8 ms, p95 ≤ 12 ms with 100 candidates;
//  1b. the same per mouse move of a pulley drag;
//  2. the longest event-loop stall while the design optimiser runs: ≤ 50 ms;
//  3. the same while the Trade-off dialog traces a Pareto front (target ≤ 16 ms).
//  4. the longest event-loop stall while a 100×100 design map and a 10 000-sample tolerance band
//     run at once: ≤ 16 ms.
// A figure is the time from the event until the event loop is idle again with every repaint
// done (the canvas painted, then a pass of the loop that painted nothing), so work deferred to
// a later turn of the loop is counted as well.
// Run offscreen: QT_QPA_PLATFORM=offscreen build/dev/tests/widgets/bench_workspace
//     [iterations] [--no-optimizer] [--no-map] [--paints] [--grab DIR]
// --paints lists the widgets that repaint or are laid out again per move of the drag.
// --grab DIR writes DIR/idle.png and DIR/drag.png (the window at 1280×800, then in the middle of
// a pulley drag; screen-*.png: what was painted on screen, the others: QWidget::grab()) and exits:
// screenshots to compare two builds pixel by pixel.
#include "guienvironment.h"
#include "design/designmapview.h"
#include "design/designmodel.h"
#include "design/designworkspace.h"
#include "shell/mainwindow.h"
#include "design/optimizationrunner.h"
#include "design/optimizedialog.h"
#include "design/paretoview.h"
#include "design/analysisplots.h"
#include "design/designcanvas.h"
#include "design/parameterpanel.h"
#include "design/tolerancepanel.h"

#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QGraphicsView>
#include <QHash>
#include <QMouseEvent>
#include <QSet>
#include <QScreen>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <vector>

using namespace dextra;

namespace {

/// The longest gap between the ticks of a 1 ms timer: how long the event loop was blocked, while
/// the window is repainted every 16 ms as a user watching it would have it.
struct StallMeter
{
    QElapsedTimer sinceTick;
    double longest = 0;
    int ticks = 0;
    QTimer ticker;
    QTimer repainter;

    explicit StallMeter(QWidget *window)
    {
        ticker.setInterval(1);
        QObject::connect(&ticker, &QTimer::timeout, [this] {
            if (sinceTick.isValid())
                longest = std::max(longest, double(sinceTick.nsecsElapsed()) / 1e6);
            sinceTick.start();
            ++ticks;
        });
        repainter.setInterval(16);
        QObject::connect(&repainter, &QTimer::timeout, window, [window] { window->update(); });
    }
    void start()
    {
        ticker.start();
        repainter.start();
    }
    void stop()
    {
        ticker.stop();
        repainter.stop();
    }
};

/// Notes which widgets received a paint event, and how many paint events there were.
class PaintCounter : public QObject
{
public:
    QSet<QObject *> painted;
    qint64 total = 0;
    bool eventFilter(QObject *o, QEvent *e) override
    {
        if (e->type() == QEvent::Paint) {
            painted.insert(o);
            ++total;
        }
        return false;
    }
};

/// Runs the event loop until `mustPaint` has painted and a further pass painted nothing (or 5 s
/// passed: then false).
bool runUntilRepainted(PaintCounter &counter, QObject *mustPaint)
{
    QElapsedTimer bound;
    bound.start();
    qint64 before = -1;
    while (before != counter.total || !counter.painted.contains(mustPaint)) {
        if (bound.elapsed() > 5000)
            return false;
        before = counter.total;
        QApplication::processEvents();
    }
    return true;
}

/// With --paints: which widgets repaint or are laid out again during the drag, per move.
class WindowActivity : public QObject
{
public:
    bool recording = false;
    QHash<QString, int> counts;
    bool eventFilter(QObject *o, QEvent *e) override
    {
        if (recording && o->isWidgetType() && (e->type() == QEvent::Paint || e->type() == QEvent::LayoutRequest)) {
            const QObject *parent = o->parent();
            const auto name = [](const QObject *x) {
                return QString::fromLatin1(x->metaObject()->className()) + QLatin1Char('/') + x->objectName();
            };
            counts[(e->type() == QEvent::Paint ? QStringLiteral("paint   ") : QStringLiteral("layout  ")) + name(o)
                   + (parent ? QStringLiteral(" in ") + name(parent) : QString())]++;
        }
        return false;
    }
    void print(int moves) const
    {
        QList<std::pair<int, QString>> rows;
        for (auto it = counts.begin(); it != counts.end(); ++it)
            rows.append({it.value(), it.key()});
        std::sort(rows.begin(), rows.end(), [](const auto &a, const auto &b) { return a.first > b.first; });
        for (const auto &[n, what] : rows)
            std::printf("  %5.2f per move  %s\n", double(n) / moves, qPrintable(what));
    }
};

/// CPU time of the whole process (every thread: Qt fills large areas on pool threads), ms.
double processCpuMs()
{
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) / 1e6;
}

double percentile(std::vector<double> v, double p)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[size_t(p * double(v.size() - 1) + 0.5)];
}

void sendMouse(QWidget *w, QEvent::Type type, QPoint p, Qt::MouseButton button, Qt::MouseButtons buttons)
{
    QMouseEvent e(type, QPointF(p), QPointF(w->mapToGlobal(p)), button, buttons, Qt::NoModifier);
    QApplication::sendEvent(w, &e);
}

} // namespace

/// 3. A 100×100 stroke-time map (the dock in front) and a 10 000-sample band at once.
int measureMapAndBand(MainWindow &window)
{
    DesignMapView *view = window.design()->designMap();
    TolerancePanel *tolerance = window.design()->tolerancePanel();
    window.findChild<QDockWidget *>(QStringLiteral("designMapDock"))->raise();
    QApplication::processEvents();
    QEventLoop loop;
    bool mapDone = false, bandDone = false;
    QObject::connect(view, &DesignMapView::mapUpdated, &loop, [&] {
        mapDone = view->map() && view->map()->complete() && view->map()->spec.x.size == 100;
        if (mapDone && bandDone)
            loop.quit();
    });
    QObject::connect(tolerance, &TolerancePanel::bandChanged, &loop, [&] {
        bandDone = tolerance->band().has_value();
        if (mapDone && bandDone)
            loop.quit();
    });
    StallMeter stalls(&window);
    QElapsedTimer clock;
    clock.start();
    stalls.start();
    DesignMapSpec spec = view->spec();
    spec.x.size = spec.y.size = 100;
    spec.result = MapResult::StrokeTime;
    view->setSpec(spec);
    tolerance->run();
    QTimer::singleShot(60000, &loop, &QEventLoop::quit);
    loop.exec();
    stalls.stop();
    std::printf("100x100 stroke-time map and 10000-sample tolerance band at once (%s, %.0f ms): longest event-loop "
                "stall %.2f ms over %d ticks (target <= 16 ms)\n",
                mapDone && bandDone ? "both done" : "TIMED OUT", double(clock.elapsed()), stalls.longest, stalls.ticks);
    return mapDone && bandDone ? 0 : 1;
}

int main(int argc, char **argv)
{
    const ThrowAwayGuiEnvironment environment;
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("DextraBench"));
    int iterations = 200;
    bool optimizer = true;
    bool map = true;
    bool paints = false;
    QString grabDir;
    const QStringList args = QApplication::arguments();
    for (int i = 1; i < args.size(); ++i) {
        if (args[i] == QLatin1String("--no-optimizer"))
            optimizer = false;
        else if (args[i] == QLatin1String("--no-map"))
            map = false;
        else if (args[i] == QLatin1String("--paints"))
            paints = true;
        else if (args[i] == QLatin1String("--grab") && i + 1 < args.size())
            grabDir = args[++i];
        else
            iterations = std::max(10, args[i].toInt());
    }

    MainWindow window;
    window.design()->setMessageSink([](const QString &, const QString &text) { std::fprintf(stderr, "%s\n", qPrintable(text)); });
    window.design()->setSaveQuestion([](const QString &) { return QMessageBox::Discard; });
    window.design()->newDocument();
    window.resize(grabDir.isEmpty() ? QSize(1400, 900) : QSize(1280, 800));
    window.show();
    QApplication::processEvents();
    window.repaint();

    DesignCanvas *canvas = window.design()->canvas();
    QWidget *vp = canvas->viewport();
    PaintCounter counter;
    vp->installEventFilter(&counter);
    const auto views = window.design()->plots()->findChildren<QGraphicsView *>();
    for (QGraphicsView *v : views)
        v->viewport()->installEventFilter(&counter);

    if (!grabDir.isEmpty()) {
        // The same window in the same states for any build: idle, then half-way through a drag
        // with the pointer's read-out shown.
        QDir().mkpath(grabDir);
        runUntilRepainted(counter, vp);
        // Both what the window paints on screen (the offscreen platform's backing store) and a
        // fresh render of the widgets.
        const auto save = [&](const QString &name) {
            const QDir dir(grabDir);
            return window.screen()->grabWindow(window.winId()).save(dir.filePath(QStringLiteral("screen-") + name))
                   && window.grab().save(dir.filePath(name));
        };
        const bool idle = save(QStringLiteral("idle.png"));
        const QPoint start = canvas->handleViewPos(DesignCanvas::Handle::PulleyCentre);
        sendMouse(vp, QEvent::MouseMove, start, Qt::NoButton, Qt::NoButton);
        sendMouse(vp, QEvent::MouseButtonPress, start, Qt::LeftButton, Qt::LeftButton);
        for (int i = 1; i <= 12; ++i) {
            counter.painted.clear();
            sendMouse(vp, QEvent::MouseMove, start + QPoint(i, i / 2), Qt::NoButton, Qt::LeftButton);
            runUntilRepainted(counter, vp);
        }
        const bool drag = save(QStringLiteral("drag.png"));
        sendMouse(vp, QEvent::MouseButtonRelease, start + QPoint(12, 6), Qt::LeftButton, Qt::NoButton);
        std::printf("%s\n", idle && drag ? "wrote idle.png and drag.png" : "cannot write the screenshots");
        return idle && drag ? 0 : 1;
    }

    // 1. A spin-box edit of L (as typing + Enter does), then the event loop runs until idle: Qt
    //    repaints every dirty region (canvas, the three charts, the changed spin boxes), as it
    //    would on screen. The paint counter also checks that every chart did repaint on every
    //    change. Second figure: the worst case, a forced repaint of the whole window.
    QDoubleSpinBox *spin = window.design()->parameterPanel()->spinBox(ParameterPanel::L);
    std::vector<double> ms, full, cpu;
    ms.reserve(size_t(iterations));
    full.reserve(size_t(iterations));
    QElapsedTimer clock;
    int missed = 0;
    int stuck = 0;
    for (int i = 0; i < iterations; ++i) {
        const double value = 6.9 + 4.0 * ((i % 20 + 1) / 20.0); // mm, never the current value
        counter.painted.clear();
        const double cpu0 = processCpuMs();
        clock.start();
        spin->setValue(value);
        if (!runUntilRepainted(counter, vp))
            ++stuck;
        ms.push_back(double(clock.nsecsElapsed()) / 1e6);
        cpu.push_back(processCpuMs() - cpu0);
        if (counter.painted.size() < views.size() + 1)
            ++missed;
        clock.start();
        window.repaint();
        full.push_back(ms.back() + double(clock.nsecsElapsed()) / 1e6);
    }
    std::printf("parameter change -> canvas + %d charts repainted (%d candidates, %d runs): median %.2f ms, "
                "p95 %.2f ms, max %.2f ms (target median <= 8 ms, p95 <= 12 ms); runs where a view did not "
                "repaint: %d, did not settle: %d\n",
                int(views.size()), window.design()->model()->design().candidates, iterations, percentile(ms, 0.5),
                percentile(ms, 0.95), percentile(ms, 1.0), missed, stuck);
    std::printf("  CPU time of the process per change: median %.2f ms, p95 %.2f ms\n", percentile(cpu, 0.5),
                percentile(cpu, 0.95));
    std::printf("  worst case, plus a forced repaint of the whole 1400x900 window: median %.2f ms, p95 %.2f ms\n",
                percentile(full, 0.5), percentile(full, 0.95));

    // 1b. A drag of the pulley centre: per mouse move, design change + analysis + repaint.
    {
        const QPoint start = canvas->handleViewPos(DesignCanvas::Handle::PulleyCentre);
        sendMouse(vp, QEvent::MouseButtonPress, start, Qt::LeftButton, Qt::LeftButton);
        WindowActivity activity;
        if (paints)
            app.installEventFilter(&activity);
        activity.recording = paints;
        std::vector<double> moves, moveCpu;
        int chartsMissed = 0;
        stuck = 0;
        for (int i = 1; i <= iterations; ++i) {
            const QPoint p = start + QPoint((i % 40) - 20, (i % 30) / 3);
            counter.painted.clear();
            const double cpu0 = processCpuMs();
            clock.start();
            sendMouse(vp, QEvent::MouseMove, p, Qt::NoButton, Qt::LeftButton);
            if (!runUntilRepainted(counter, vp))
                ++stuck;
            moves.push_back(double(clock.nsecsElapsed()) / 1e6);
            moveCpu.push_back(processCpuMs() - cpu0);
            if (counter.painted.size() < views.size() + 1)
                ++chartsMissed;
        }
        activity.recording = false;
        sendMouse(vp, QEvent::MouseButtonRelease, start, Qt::LeftButton, Qt::NoButton);
        std::printf("drag of the pulley centre, per mouse move -> repainted: median %.2f ms, p95 %.2f ms, max %.2f ms "
                    "(target median <= 8 ms, p95 <= 12 ms); moves where a chart did not repaint: %d, did not "
                    "settle: %d\n",
                    percentile(moves, 0.5), percentile(moves, 0.95), percentile(moves, 1.0), chartsMissed, stuck);
        std::printf("  CPU time of the process per move: median %.2f ms, p95 %.2f ms\n", percentile(moveCpu, 0.5),
                    percentile(moveCpu, 0.95));
        if (paints)
            activity.print(iterations);
    }

    if (!optimizer)
        return map ? measureMapAndBand(window) : 0;

    // 2. Event-loop stalls while the optimiser runs: a 1 ms timer notes the longest gap between
    //    its ticks, while the GUI keeps repainting the window (as a user watching it would).
    OptimizeDialog *dialog = window.design()->optimizeDialog();
    DesignOptimizationSpec spec = DesignOptimizationSpec::around(
        window.design()->model()->design().geometry, {DesignVariable::RA, DesignVariable::RB, DesignVariable::H, DesignVariable::L});
    spec.algorithm = QStringLiteral("isres");
    if (!designAlgorithms().contains(spec.algorithm))
        spec.algorithm = designAlgorithms().constFirst();
    spec.maxEvaluations = 20000; // a few seconds of work
    dialog->setSpec(spec);
    dialog->show();
    StallMeter stalls(&window);
    int progressSignals = 0;
    QObject::connect(dialog->runner(), &OptimizationRunner::progress, [&] { ++progressSignals; });
    QEventLoop loop;
    OptimizationOutcome outcome;
    QObject::connect(dialog->runner(), &OptimizationRunner::finished, [&](const OptimizationOutcome &o) {
        outcome = o;
        loop.quit();
    });
    QElapsedTimer runClock;
    runClock.start();
    stalls.start();
    dialog->run();
    loop.exec();
    stalls.stop();
    std::printf("optimiser (%s, %d evaluations, %.0f ms, %d progress signals): longest event-loop stall %.2f ms "
                "over %d ticks (target <= 50 ms)%s\n",
                qPrintable(spec.algorithm), outcome.result.evaluations, double(runClock.elapsed()), progressSignals,
                stalls.longest, stalls.ticks, outcome.ok ? "" : qPrintable(QStringLiteral(" error: ") + outcome.error));
    dialog->hide();

    // 3. The same while a Pareto front of 60 points over R_A and H is traced, the front's plot
    //    and progress updating on the GUI thread.
    ParetoView *pareto = window.design()->paretoView();
    DesignOptimizationSpec base = DesignOptimizationSpec::around(window.design()->model()->design().geometry,
                                                                 {DesignVariable::RA, DesignVariable::H});
    base.variables[size_t(DesignVariable::RA)] = {true, 0.05, 0.15};
    base.maxStroke = 1.2;
    base.maxEvaluations = 150;
    pareto->setSpec(base);
    pareto->pointsBox()->setValue(60);
    pareto->show();
    StallMeter frontStalls(&window);
    ParetoOutcome front;
    QObject::connect(pareto, &ParetoView::finished, [&](const ParetoOutcome &o) {
        front = o;
        loop.quit();
    });
    runClock.start();
    frontStalls.start();
    pareto->run();
    loop.exec();
    frontStalls.stop();
    std::printf("pareto front (%d runs, %d evaluations, %d points, %.0f ms): longest event-loop stall %.2f ms "
                "over %d ticks (target <= 16 ms)%s\n",
                front.front.runs, front.front.evaluations, int(front.front.points.size()), double(runClock.elapsed()),
                frontStalls.longest, frontStalls.ticks, front.ok ? "" : qPrintable(QStringLiteral(" error: ") + front.error));
    pareto->hide();
    return map ? measureMapAndBand(window) : 0;
}
