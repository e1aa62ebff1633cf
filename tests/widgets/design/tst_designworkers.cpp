// SPDX-License-Identifier: GPL-3.0-or-later
// What the Design workspace computes off the GUI thread: the optimiser (progress, one undo step,
// the history, Cancel) and the sweeps of the paper solver and a fine grid, previewed at once.
#include "design/analysisplots.h"
#include "design/comparepanel.h"
#include "design/designcanvas.h"
#include "design/designmodel.h"
#include "design/optimizationrunner.h"
#include "design/optimizedialog.h"
#include "design/parameterpanel.h"
#include "common/plotwidget.h"
#include "designworkspacefixture.h"

#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QThread>
#include <QUndoStack>

#include <gtest/gtest.h>

using namespace dextra;

TEST_F(DesignWorkspaceTest, OptimiserRunsOffTheGuiThreadReportsProgressAndAppliesOneStep)
{
    OptimizeDialog *dialog = window->design()->optimizeDialog();
    window->design()->showOptimizeDialog();
    dialog->varyBox(DesignVariable::RA)->setChecked(true);
    OptimizationRunner *runner = dialog->runner();
    QSignalSpy progress(runner, &OptimizationRunner::progress);
    QSignalSpy finished(runner, &OptimizationRunner::finished);
    const int steps = model->undoStack()->count();
    const Design before = model->design();

    QTest::mouseClick(dialog->runButton(), Qt::LeftButton);
    EXPECT_TRUE(runner->isRunning());
    ASSERT_TRUE(finished.wait(20000));
    ASSERT_TRUE(finished.front().front().value<OptimizationOutcome>().ok)
        << dialog->statusLabel()->text().toStdString();

    EXPECT_GT(progress.count(), 0);
    ASSERT_NE(runner->lastWorkerThread(), nullptr);
    EXPECT_NE(runner->lastWorkerThread(), QThread::currentThread());
    ASSERT_EQ(window->design()->history().size(), 1u);
    const DesignOptimizationResult &r = window->design()->history().front();
    EXPECT_FALSE(r.cancelled);
    if (r.feasible) {
        EXPECT_EQ(model->undoStack()->count(), steps + 1) << "the result is one undo step";
        EXPECT_EQ(model->design(), r.optimized);
        model->undoStack()->undo();
        EXPECT_EQ(model->design(), before);
        // Re-applying from the history.
        window->design()->historyList()->setCurrentRow(0);
        QTest::mouseClick(window->findChild<QPushButton *>(QStringLiteral("historyApply")), Qt::LeftButton);
        EXPECT_EQ(model->design(), r.optimized);
    }
    EXPECT_EQ(dialog->progressBar()->value(), dialog->progressBar()->maximum());
}

TEST_F(DesignWorkspaceTest, CancelStopsTheOptimiser)
{
    OptimizeDialog *dialog = window->design()->optimizeDialog();
    window->design()->showOptimizeDialog();
    for (DesignVariable v : {DesignVariable::RA, DesignVariable::RB, DesignVariable::H, DesignVariable::L})
        dialog->varyBox(v)->setChecked(true);
    DesignOptimizationSpec spec = dialog->spec();
    spec.maxEvaluations = 100000;
    spec.relativeTolerance = 0;
    spec.algorithm = QStringLiteral("isres"); // a global method: keeps evaluating until told to stop
    if (!designAlgorithms().contains(spec.algorithm))
        spec.algorithm = designAlgorithms().constFirst();
    dialog->setSpec(spec);
    OptimizationRunner *runner = dialog->runner();
    QSignalSpy progress(runner, &OptimizationRunner::progress);
    QSignalSpy finished(runner, &OptimizationRunner::finished);
    const Design before = model->design();

    QTest::mouseClick(dialog->runButton(), Qt::LeftButton);
    ASSERT_TRUE(progress.wait(10000));
    QTest::mouseClick(dialog->cancelButton(), Qt::LeftButton);
    ASSERT_TRUE(finished.wait(10000)) << "Cancel must stop the run";

    ASSERT_EQ(window->design()->history().size(), 1u);
    EXPECT_TRUE(window->design()->history().front().cancelled);
    EXPECT_LT(window->design()->history().front().evaluations, 100000);
    EXPECT_EQ(model->design(), before) << "a cancelled run is listed, not applied";
    EXPECT_TRUE(dialog->runButton()->isEnabled());
}

TEST_F(DesignWorkspaceTest, PaperSolverRunsOnAWorkerAndReplacesTheExactPreview)
{
    const double exactDelta = model->analysis().stroke.deltaThetaA;
    QSignalSpy analysed(model, &DesignModel::analysisChanged);
    QComboBox *solver = window->design()->parameterPanel()->solverBox();
    solver->setCurrentIndex(solver->findData(int(Solver::Paper)));
    EXPECT_EQ(model->design().solver, Solver::Paper);
    EXPECT_TRUE(model->analysisPending()) << "the paper sweep runs off the GUI thread";
    // What the GUI shows meanwhile is the exact answer, so the paper sweep cannot have run on
    // the GUI thread (how fast that is, is bench_workspace's business, not a test's).
    EXPECT_EQ(model->analysis().sweep.design.solver, Solver::Exact) << "the GUI shows the exact answer at once";
    for (int i = 0; i < 200 && model->analysisPending(); ++i)
        analysed.wait(100);
    ASSERT_FALSE(model->analysisPending());
    EXPECT_EQ(model->analysis().sweep.design.solver, Solver::Paper);
    EXPECT_NEAR(model->analysis().stroke.deltaThetaA, exactDelta, 0.02) << "the paper's method is close to exact";
}

TEST_F(DesignWorkspaceTest, AVeryFineGridSweepsOnAWorkerAndStillDrawsTheFamily)
{
    QSignalSpy analysed(model, &DesignModel::analysisChanged);
    QSpinBox *k = window->design()->parameterPanel()->candidatesBox();
    k->selectAll();
    QTest::keyClicks(k, QStringLiteral("20000"));
    QTest::keyClick(k, Qt::Key_Return);
    ASSERT_EQ(model->design().candidates, 20000);
    EXPECT_TRUE(model->analysisPending());
    EXPECT_GT(window->design()->plots()->familyPlot()->seriesData(0).size(), 10) << "the quick preview is drawn at once";
    for (int i = 0; i < 300 && model->analysisPending(); ++i)
        analysed.wait(100);
    ASSERT_FALSE(model->analysisPending());
    EXPECT_EQ(model->analysis().sweep.candidates.size(), 20000u);
    EXPECT_GT(window->design()->plots()->familyPlot()->seriesData(0).size(), 10);
    EXPECT_GT(window->design()->plots()->familyPlot()->seriesData(AnalysisPlots::kSpread - 1).size(), 10);
}

TEST_F(DesignWorkspaceTest, DraggingWithThePaperSolverAndAReferenceDoesNotFreeze)
{
    QComboBox *solver = window->design()->parameterPanel()->solverBox();
    solver->setCurrentIndex(solver->findData(int(Solver::Paper)));
    QTest::mouseClick(window->design()->comparePanel()->pinButton(), Qt::LeftButton);
    const QPoint from = canvas->handleViewPos(DesignCanvas::Handle::PulleyCentre);
    QTest::mousePress(canvas->viewport(), Qt::LeftButton, {}, from);
    // Each move answers at once with the quick exact preview of the moved design; the paper
    // sweep never runs on the GUI thread (its speed is bench_workspace's business).
    for (int i = 1; i <= 10; ++i) {
        QSignalSpy answered(model, &DesignModel::analysisChanged);
        moveWith(canvas->viewport(), from + QPoint(2 * i, 0), {});
        ASSERT_GE(answered.count(), 1) << "move " << i;
        EXPECT_EQ(model->analysis().sweep.design.solver, Solver::Exact) << "move " << i;
        EXPECT_EQ(model->analysis().sweep.design.geometry, model->design().geometry) << "move " << i;
        EXPECT_EQ(model->design().solver, Solver::Paper);
        QApplication::processEvents();
    }
    QTest::mouseRelease(canvas->viewport(), Qt::LeftButton, {}, from + QPoint(20, 0));
    QSignalSpy analysed(model, &DesignModel::analysisChanged);
    for (int i = 0; i < 200 && model->analysisPending(); ++i)
        analysed.wait(100);
    EXPECT_FALSE(model->analysisPending());
    EXPECT_EQ(model->analysis().sweep.design.solver, Solver::Paper); // the full answer replaced the preview
    EXPECT_FALSE(containsNan(window->design()->comparePanel()->table()->item(2, 2)->text()));
}
