// SPDX-License-Identifier: GPL-3.0-or-later
// bench_firstpicture: a log opened in the Recordings workspace, from open() until its plots
// have been painted once (offscreen). Not a test; run by hand:
//   QT_QPA_PLATFORM=offscreen build/dev/tests/widgets/bench_firstpicture FILE [runs (default 3)]
// (bench_recording writes a 10⁷-row FILE: bench_recording 10000000 FILE). Prints each run's
// wall and process CPU time to the first picture, and when the as-built report arrived.
#include "recording/recordingplot.h"
#include "recording/recordingsworkspace.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QEvent>
#include <QEventLoop>
#include <QTimer>
#include <QSignalSpy>
#include <QTest>

#include <cstdio>
#include <ctime>

namespace {

/// Ends `loop` once the plot has been painted after the file opened.
struct PaintWatch : QObject
{
    QEventLoop *loop = nullptr;
    bool opened = false;
    bool eventFilter(QObject *, QEvent *e) override
    {
        if (opened && e->type() == QEvent::Paint)
            QTimer::singleShot(0, loop, &QEventLoop::quit); // after this paint is done
        return false;
    }
};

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
        QTest::qWait(50);
        QEventLoop loop;
        PaintWatch watch;
        watch.loop = &loop;
        dextra::RecordingPlot *plot = w.plots().front();
        plot->installEventFilter(&watch);
        bool refused = false;
        QObject::connect(&w, &dextra::RecordingsWorkspace::opened, &loop, [&watch] { watch.opened = true; });
        QObject::connect(&w, &dextra::RecordingsWorkspace::failed, &loop, [&] {
            refused = true;
            loop.quit();
        });
        QElapsedTimer timer;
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
        std::printf("run %d: %zu rows, first picture %.3f s (%.3f s of CPU), as-built report %.3f s\n", run + 1,
                    w.recording(0).rows, first, firstCpu, report);
    }
    return 0;
}
