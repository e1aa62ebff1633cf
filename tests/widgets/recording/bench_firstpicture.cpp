// SPDX-License-Identifier: GPL-3.0-or-later
// bench_firstpicture: a log opened in the Recordings workspace, from open() until its plots
// have been painted once (offscreen). Not a test; run by hand:
//   QT_QPA_PLATFORM=offscreen build/dev/tests/widgets/bench_firstpicture FILE [runs (default 3)]
// (bench_recording writes a 10⁷-row FILE: bench_recording 10000000 FILE). Prints each run's
// wall and process CPU time to the first picture, when the file was read and how long the
// first paint took, when the as-built report arrived, then pan and zoom frames (wheel and drag
// on the first plot, the linked plots following; each a synchronous repaint of the workspace).
#include "recording/recordingplot.h"
#include "recording/recordingsworkspace.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QEvent>
#include <QEventLoop>
#include <QTimer>
#include <QSignalSpy>
#include <QTest>

#include <QWheelEvent>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <vector>

namespace {

/// Ends `loop` once the plot has been painted after the file opened.
struct PaintWatch : QObject
{
    QEventLoop *loop = nullptr;
    QElapsedTimer *clock = nullptr;
    bool opened = false;
    qint64 openedAt = 0;     ///< ns since open(): the file was read
    qint64 paintStarted = 0; ///< ns since open(): the first paint began
    bool eventFilter(QObject *, QEvent *e) override
    {
        if (opened && e->type() == QEvent::Paint && paintStarted == 0) {
            paintStarted = clock->nsecsElapsed();
            QTimer::singleShot(0, loop, &QEventLoop::quit); // after this paint is done
        }
        return false;
    }
};

/// One repaint of the whole workspace after `step` changed the linked plots' view, in ms.
template<class Step>
double frame(QWidget &workspace, const Step &step)
{
    step();
    QElapsedTimer t;
    t.start();
    workspace.repaint(); // synchronous: every plot decimates and draws
    return t.nsecsElapsed() * 1e-6;
}

/// Zooms in 20 wheel steps about the middle, pans 20 drags of 40 px, zooms out 20 steps: the
/// frames' median and longest, in ms.
std::pair<double, double> panAndZoom(QWidget &workspace, dextra::RecordingPlot *plot)
{
    std::vector<double> ms;
    const QPointF middle(plot->width() / 2.0, plot->height() / 2.0);
    const auto wheel = [&](int delta) {
        return [&, delta] {
            QWheelEvent e(middle, plot->mapToGlobal(middle), QPoint(), QPoint(0, delta), Qt::NoButton, Qt::NoModifier,
                          Qt::NoScrollPhase, false);
            QApplication::sendEvent(plot, &e);
        };
    };
    for (int i = 0; i < 20; ++i)
        ms.push_back(frame(workspace, wheel(120)));
    QPoint at = middle.toPoint();
    QTest::mousePress(plot, Qt::LeftButton, Qt::NoModifier, at);
    for (int i = 0; i < 20; ++i)
        ms.push_back(frame(workspace, [&] {
            at.rx() += (i < 10 ? 40 : -40);
            QTest::mouseMove(plot, at);
        }));
    QTest::mouseRelease(plot, Qt::LeftButton, Qt::NoModifier, at);
    for (int i = 0; i < 20; ++i)
        ms.push_back(frame(workspace, wheel(-120)));
    if (qEnvironmentVariableIsSet("DEXTRA_BENCH_FRAMES"))
        for (double f : ms)
            std::fprintf(stderr, "%.1f ", f);
    std::sort(ms.begin(), ms.end());
    return {ms[ms.size() / 2], ms.back()};
}

} // namespace

int main(int argc, char **argv)
{
    QApplication app(argc, argv);
    if (argc < 2) {
        std::fprintf(stderr, "usage: bench_firstpicture FILE [runs]\n");
        return 2;
    }
    const QString path = QString::fromLocal8Bit(argv[1]);
    const int runs = argc > 2 ? std::atoi(argv[2]) : 3;
    for (int run = 0; run < runs; ++run) {
        dextra::RecordingsWorkspace w;
        w.setMessageSink([](const QString &, const QString &text) { std::fprintf(stderr, "%s\n", qPrintable(text)); });
        w.resize(1400, 900);
        w.show();
        if (!QTest::qWaitForWindowExposed(&w)) {
            std::fprintf(stderr, "the window was never exposed\n");
            return 1;
        }
        QEventLoop loop;
        QElapsedTimer timer;
        PaintWatch watch;
        watch.loop = &loop;
        watch.clock = &timer;
        dextra::RecordingPlot *plot = w.plots().front();
        plot->installEventFilter(&watch);
        bool refused = false;
        QObject::connect(&w, &dextra::RecordingsWorkspace::opened, &loop, [&watch, &timer] {
            watch.opened = true;
            watch.openedAt = timer.nsecsElapsed();
        });
        QObject::connect(&w, &dextra::RecordingsWorkspace::failed, &loop, [&] {
            refused = true;
            loop.quit();
        });
        const std::clock_t cpu0 = std::clock();
        timer.start();
        if (!w.open(path))
            return 1;
        loop.exec(); // idle while the worker reads: no polling
        if (refused)
            return 1;
        const double first = timer.nsecsElapsed() * 1e-9;
        const double firstCpu = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
        QSignalSpy analysed(&w, &dextra::RecordingsWorkspace::analysed);
        if (w.travel(0).empty() && !analysed.wait(120000))
            return 1;
        const double report = timer.nsecsElapsed() * 1e-9;
        const auto [frameMedian, frameMax] = panAndZoom(w, plot);
        std::printf("run %d: %zu rows, first picture %.3f s (%.3f s of CPU; read %.3f s, first paint %.0f ms), "
                    "as-built report %.3f s; pan and zoom (60 frames of the whole workspace) median %.1f ms, "
                    "longest %.1f ms\n",
                    run + 1, w.recording(0).rows, first, firstCpu, watch.openedAt * 1e-9,
                    (first * 1e9 - watch.paintStarted) * 1e-6, report, frameMedian, frameMax);
    }
    return 0;
}
