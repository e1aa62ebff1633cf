// SPDX-License-Identifier: GPL-3.0-or-later
// The trade-off dialog driven as a user would: the optimise dialog's "Trade-off…",
// Trace front, a real click on a point of the plot, Apply, Undo.
#include "common/plotwidget.h"
#include "design/designcanvas.h"
#include "design/designmodel.h"
#include "design/designworkspace.h"
#include "design/optimizedialog.h"
#include "design/paretoview.h"
#include "shell/mainwindow.h"

#include "waitfor.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QGraphicsPathItem>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTest>
#include <QThread>
#include <QUndoStack>

#include <gtest/gtest.h>

using namespace dextra;

namespace {

class ParetoViewTest : public ::testing::Test
{
protected:
    void SetUp() override
    {
        window = std::make_unique<MainWindow>();
        window->design()->setSaveQuestion([](const QString &) { return QMessageBox::Discard; });
        window->design()->newDocument();
        window->resize(1400, 900);
        window->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
        model = window->design()->model();
    }
    void TearDown() override { window.reset(); }

    /// Opens the trade-off from the optimise dialog with R_A and H varied, as a user does.
    ParetoView *openFromOptimiseDialog()
    {
        OptimizeDialog *dialog = window->design()->optimizeDialog();
        window->design()->showOptimizeDialog();
        dialog->varyBox(DesignVariable::RA)->setChecked(true);
        dialog->varyBox(DesignVariable::H)->setChecked(true);
        DesignOptimizationSpec spec = dialog->spec();
        spec.variables[size_t(DesignVariable::RA)].lower = 0.05;
        spec.variables[size_t(DesignVariable::RA)].upper = 0.15;
        spec.maxStroke = 1.2;
        spec.maxEvaluations = 150;
        dialog->setSpec(spec);
        QTest::mouseClick(dialog->paretoButton(), Qt::LeftButton);
        ParetoView *view = window->design()->paretoView();
        EXPECT_TRUE(waitFor([view] { return view->isVisible(); }, 5000));
        EXPECT_TRUE(QTest::qWaitForWindowExposed(view));
        return view;
    }

    /// Trace front clicked and waited for, with a generous bound.
    void trace(ParetoView *view, int points)
    {
        view->pointsBox()->setValue(points);
        QSignalSpy finished(view, &ParetoView::finished);
        QTest::mouseClick(view->runButton(), Qt::LeftButton);
        ASSERT_TRUE(finished.count() > 0 || finished.wait(60000)) << "the front must finish";
        ASSERT_TRUE(finished.front().front().value<ParetoOutcome>().ok) << view->statusLabel()->text().toStdString();
        QApplication::processEvents(); // the plot lays out its new ranges
    }

    std::unique_ptr<MainWindow> window;
    DesignModel *model = nullptr;
};

} // namespace

TEST_F(ParetoViewTest, TracesOffTheGuiThreadClickPreviewsApplyIsOneUndoStep)
{
    ParetoView *view = openFromOptimiseDialog();
    EXPECT_TRUE(view->spec().base.variables[size_t(DesignVariable::RA)].vary);
    EXPECT_TRUE(view->spec().base.variables[size_t(DesignVariable::H)].vary);
    EXPECT_FALSE(view->applyButton()->isEnabled()) << "nothing to apply before a point is picked";
    trace(view, 5);
    ASSERT_NE(view->lastWorkerThread(), nullptr);
    EXPECT_NE(view->lastWorkerThread(), QThread::currentThread());
    ASSERT_GE(view->front().points.size(), 3u) << view->statusLabel()->text().toStdString();
    EXPECT_EQ(view->progressBar()->value(), view->progressBar()->maximum());
    // The plot shows the core's front in ms against the margin.
    const QList<QPointF> shown = view->plot()->seriesData(0);
    ASSERT_EQ(shown.size(), int(view->front().points.size()));
    EXPECT_NEAR(shown.front().x(), 1000 * view->front().points.front().strokeTime, 1e-9);
    EXPECT_NEAR(shown.front().y(), view->front().points.front().forceMargin, 1e-12);

    // A real click next to the middle point previews it: numbers here, a ghost on the canvas,
    // the document untouched.
    const int index = int(view->front().points.size()) / 2;
    const ParetoPoint picked = view->front().points[size_t(index)];
    const Design before = model->design();
    const int steps = model->undoStack()->count();
    QTest::mouseClick(view->plot()->plotArea(), Qt::LeftButton, {}, view->pointPosition(index) + QPoint(3, -2));
    ASSERT_EQ(view->previewIndex(), std::optional<int>(index));
    EXPECT_TRUE(view->previewLabel()->text().contains(QStringLiteral("ms")));
    const DesignCanvas *canvas = window->design()->canvas();
    ASSERT_TRUE(canvas->candidate().has_value());
    EXPECT_EQ(canvas->candidate()->geometry, picked.design.geometry);
    EXPECT_FALSE(canvas->candidateItem()->path().isEmpty());
    // In sight: the view frames the candidate's pulley too.
    const QRectF visible = canvas->mapToScene(canvas->viewport()->rect()).boundingRect();
    EXPECT_TRUE(visible.contains(DesignCanvas::toScene(picked.design.geometry.pulleyCentre())));
    EXPECT_EQ(model->design(), before) << "a preview changes nothing";
    EXPECT_EQ(model->undoStack()->count(), steps);

    // A click far from every point keeps the preview.
    QTest::mouseClick(view->plot()->plotArea(), Qt::LeftButton, {}, QPoint(2, 2));
    EXPECT_EQ(view->previewIndex(), std::optional<int>(index));

    // Apply: the picked geometry as one undo step, and the ghost gone.
    ASSERT_TRUE(view->applyButton()->isEnabled());
    QTest::mouseClick(view->applyButton(), Qt::LeftButton);
    EXPECT_EQ(model->design().geometry, picked.design.geometry);
    EXPECT_EQ(model->undoStack()->count(), steps + 1);
    EXPECT_FALSE(canvas->candidate().has_value());
    // The current-design marker moves onto the applied point.
    const QList<QPointF> current = view->plot()->seriesData(3);
    ASSERT_EQ(current.size(), 1);
    EXPECT_NEAR(current.front().x(), 1000 * picked.strokeTime, 1e-6);

    // Undo: back to the design before, exactly.
    model->undoStack()->undo();
    EXPECT_EQ(model->design(), before);
}

TEST_F(ParetoViewTest, CancelStopsTheTraceAndClosingRemovesTheGhost)
{
    ParetoView *view = openFromOptimiseDialog();
    view->pointsBox()->setValue(200);
    QSignalSpy finished(view, &ParetoView::finished);
    QTest::mouseClick(view->runButton(), Qt::LeftButton);
    EXPECT_TRUE(view->isRunning());
    EXPECT_TRUE(view->cancelButton()->isEnabled());
    QTest::mouseClick(view->cancelButton(), Qt::LeftButton);
    ASSERT_TRUE(finished.count() > 0 || finished.wait(30000)) << "Cancel must stop the trace";
    EXPECT_FALSE(view->isRunning());
    EXPECT_TRUE(view->runButton()->isEnabled());
    EXPECT_LT(view->front().runs, 200);

    trace(view, 3);
    ASSERT_FALSE(view->front().points.empty());
    QTest::mouseClick(view->plot()->plotArea(), Qt::LeftButton, {}, view->pointPosition(0));
    ASSERT_TRUE(window->design()->canvas()->candidate().has_value());
    view->hide();
    EXPECT_FALSE(window->design()->canvas()->candidate().has_value());
}

TEST_F(ParetoViewTest, TheObjectiveComboRunsTheChosenObjective)
{
    OptimizeDialog *dialog = window->design()->optimizeDialog();
    window->design()->showOptimizeDialog();
    QComboBox *combo = dialog->objectiveCombo();
    ASSERT_EQ(combo->count(), 5); // J, time, force, footprint, robust time
    EXPECT_EQ(dialog->spec().objective, DesignObjective::J) << "J stays the default";
    combo->setCurrentIndex(combo->findData(int(DesignObjective::Time)));
    EXPECT_EQ(dialog->spec().objective, DesignObjective::Time);
    dialog->varyBox(DesignVariable::RA)->setChecked(true);
    QSignalSpy ready(dialog, &OptimizeDialog::resultReady);
    QTest::mouseClick(dialog->runButton(), Qt::LeftButton);
    ASSERT_TRUE(ready.count() > 0 || ready.wait(60000));
    const auto r = ready.front().front().value<DesignOptimizationResult>();
    EXPECT_EQ(r.objective, DesignObjective::Time);
    EXPECT_TRUE(dialog->statusLabel()->text().contains(QStringLiteral("ms"))) << dialog->statusLabel()->text().toStdString();
}
