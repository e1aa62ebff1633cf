// SPDX-License-Identifier: GPL-3.0-or-later
// Benchmarks of the Design workspace (not a ctest; issue #3 targets):
//  1. parameter change → canvas and plots repainted: median ≤ 16 ms with 100 candidates;
//  2. the longest event-loop stall while the design optimiser runs: ≤ 50 ms.
// Run offscreen: QT_QPA_PLATFORM=offscreen build-gui/tests/widgets/bench_workspace [iterations]
#include "designmodel.h"
#include "mainwindow.h"
#include "optimizationrunner.h"
#include "optimizedialog.h"
#include "parameterpanel.h"

#include <QApplication>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QSettings>
#include <QTemporaryDir>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <vector>

using namespace dextra;

namespace {

double percentile(std::vector<double> v, double p)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[size_t(p * double(v.size() - 1) + 0.5)];
}

} // namespace

int main(int argc, char **argv)
{
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QTemporaryDir settingsDir;
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settingsDir.path());
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("DextraBench"));
    const int iterations = argc > 1 ? std::max(10, QString::fromLocal8Bit(argv[1]).toInt()) : 200;

    MainWindow window;
    window.setMessageSink([](const QString &, const QString &text) { std::fprintf(stderr, "%s\n", qPrintable(text)); });
    window.setSaveQuestion([](const QString &) { return QMessageBox::Discard; });
    window.newDocument();
    window.resize(1400, 900);
    window.show();
    QApplication::processEvents();
    window.repaint();

    // 1. A spin-box edit of L (as typing + Enter does), then everything the event loop would do,
    //    then a synchronous repaint of the whole window (canvas, three charts, panels).
    QDoubleSpinBox *spin = window.parameterPanel()->spinBox(ParameterPanel::L);
    std::vector<double> ms;
    ms.reserve(size_t(iterations));
    QElapsedTimer clock;
    for (int i = 0; i < iterations; ++i) {
        const double value = 6.9 + 4.0 * ((i % 20) / 20.0); // mm
        clock.start();
        spin->setValue(value);
        QApplication::processEvents();
        window.repaint();
        QApplication::processEvents();
        ms.push_back(double(clock.nsecsElapsed()) / 1e6);
    }
    std::printf("parameter change -> canvas + plots repainted (%d candidates, %d runs): median %.2f ms, "
                "p95 %.2f ms, max %.2f ms (target median <= 16 ms)\n",
                window.model()->design().candidates, iterations, percentile(ms, 0.5), percentile(ms, 0.95),
                percentile(ms, 1.0));

    // 2. Event-loop stalls while the optimiser runs: a 1 ms timer notes the longest gap between
    //    its ticks, while the GUI keeps repainting the window (as a user watching it would).
    OptimizeDialog *dialog = window.optimizeDialog();
    DesignOptimizationSpec spec = DesignOptimizationSpec::around(
        window.model()->design().geometry, {DesignVariable::RA, DesignVariable::RB, DesignVariable::H, DesignVariable::L});
    spec.algorithm = QStringLiteral("isres");
    if (!designAlgorithms().contains(spec.algorithm))
        spec.algorithm = designAlgorithms().constFirst();
    spec.maxEvaluations = 20000; // a few seconds of work
    dialog->setSpec(spec);
    dialog->show();
    QElapsedTimer sinceTick;
    double longest = 0;
    int ticks = 0;
    int progressSignals = 0;
    QTimer ticker;
    ticker.setInterval(1);
    QObject::connect(&ticker, &QTimer::timeout, [&] {
        if (sinceTick.isValid())
            longest = std::max(longest, double(sinceTick.nsecsElapsed()) / 1e6);
        sinceTick.start();
        ++ticks;
    });
    QTimer repainter;
    repainter.setInterval(16);
    QObject::connect(&repainter, &QTimer::timeout, [&] { window.update(); });
    QObject::connect(dialog->runner(), &OptimizationRunner::progress, [&] { ++progressSignals; });
    QEventLoop loop;
    OptimizationOutcome outcome;
    QObject::connect(dialog->runner(), &OptimizationRunner::finished, [&](const OptimizationOutcome &o) {
        outcome = o;
        loop.quit();
    });
    QElapsedTimer runClock;
    runClock.start();
    ticker.start();
    repainter.start();
    dialog->run();
    loop.exec();
    ticker.stop();
    repainter.stop();
    std::printf("optimiser (%s, %d evaluations, %.0f ms, %d progress signals): longest event-loop stall %.2f ms "
                "over %d ticks (target <= 50 ms)%s\n",
                qPrintable(spec.algorithm), outcome.result.evaluations, double(runClock.elapsed()), progressSignals,
                longest, ticks, outcome.ok ? "" : qPrintable(QStringLiteral(" error: ") + outcome.error));
    return 0;
}
