// SPDX-License-Identifier: GPL-3.0-or-later
// The Design workspace driven as a user would: synthetic mouse and key events on the real
// window (offscreen), checked against the geometry the core defines.
#include "design/analysisplots.h"
#include "design/comparepanel.h"
#include "design/designcanvas.h"
#include "design/designmodel.h"
#include "design/designworkspace.h"
#include "shell/mainwindow.h"
#include "design/optimizationrunner.h"
#include "design/optimizedialog.h"
#include "design/parameterpanel.h"
#include "design/tensionplot.h"
#include "common/plotwidget.h"
#include "common/settings.h"
#include "design/strokepreview.h"

#include "dextra/design/designfile.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QMimeData>
#include <QSpinBox>
#include <QTabWidget>
#include <QToolButton>
#include <QDoubleSpinBox>
#include <QFile>
#include <QGraphicsPathItem>
#include <QLabel>
#include <QListWidget>
#include <QMouseEvent>
#include <QProgressBar>
#include <QRegularExpression>
#include <QPushButton>
#include <QSet>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

using namespace dextra;

namespace {

/// A move with buttons and modifiers held: QTest::mouseMove cannot carry modifiers.
void moveWith(QWidget *w, QPoint pos, Qt::KeyboardModifiers mods)
{
    QMouseEvent e(QEvent::MouseMove, QPointF(pos), QPointF(w->mapToGlobal(pos)), Qt::NoButton, Qt::LeftButton, mods);
    QApplication::sendEvent(w, &e);
}

/// Press on `from`, move there in a few steps, release on `to`: a real drag.
void drag(QWidget *viewport, QPoint from, QPoint to, Qt::KeyboardModifiers mods = {})
{
    QTest::mousePress(viewport, Qt::LeftButton, mods, from);
    constexpr int kSteps = 5;
    for (int i = 1; i <= kSteps; ++i)
        moveWith(viewport, from + (to - from) * i / kSteps, mods);
    QTest::mouseRelease(viewport, Qt::LeftButton, mods, to);
}

bool containsNan(const QString &s)
{
    // Whole words: "infeasible" is a fine word, "inf" and "nan" are not numbers.
    static const QRegularExpression bad(QStringLiteral("\\b(nan|inf|-inf)\\b"),
                                        QRegularExpression::CaseInsensitiveOption);
    return s.contains(bad);
}

} // namespace

class DesignWorkspaceTest : public ::testing::Test
{
protected:
    void SetUp() override
    {
        window = std::make_unique<MainWindow>();
        window->design()->setMessageSink([this](const QString &title, const QString &text) {
            messages << (title + QLatin1Char('|') + text);
        });
        window->design()->setSaveQuestion([this](const QString &) { return saveAnswer; });
        window->design()->setSavePathQuestion([this](const QString &, const QString &) { return savePath; });
        window->design()->newDocument();
        window->resize(1400, 900);
        window->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
        canvas = window->design()->canvas();
        canvas->fitToView();
        QApplication::processEvents();
        model = window->design()->model();
        ppm = canvas->pixelsPerMm();
        ASSERT_GT(ppm, 1.0) << "the mechanism should be framed at a usable scale";
    }

    void TearDown() override
    {
        window->design()->setSaveQuestion([](const QString &) { return QMessageBox::Discard; });
        window.reset();
    }

    QDoubleSpinBox *spin(ParameterPanel::Field f) const { return window->design()->parameterPanel()->spinBox(f); }
    Eigen::Vector2d designPointAt(QPoint viewPos) const
    {
        return DesignCanvas::fromScene(canvas->mapToScene(viewPos));
    }

    std::unique_ptr<MainWindow> window;
    DesignCanvas *canvas = nullptr;
    DesignModel *model = nullptr;
    double ppm = 0;
    QStringList messages;
    QMessageBox::StandardButton saveAnswer = QMessageBox::Cancel;
    QString savePath;
};

TEST_F(DesignWorkspaceTest, OpensOnTheTableIIIDesign)
{
    const Geometry &g = model->design().geometry;
    EXPECT_DOUBLE_EQ(g.rA, 0.1126);
    EXPECT_DOUBLE_EQ(g.rB, 0.008);
    EXPECT_DOUBLE_EQ(g.h, 0.1233);
    EXPECT_DOUBLE_EQ(g.l, 0.0069);
    EXPECT_TRUE(model->analysis().valid);
    EXPECT_TRUE(model->analysis().stroke.feasible);
    EXPECT_FALSE(window->isWindowModified());
    EXPECT_NEAR(spin(ParameterPanel::RA)->value(), 112.6, 1e-9);
    EXPECT_TRUE(canvas->warningText().isEmpty());
}

TEST_F(DesignWorkspaceTest, DraggingThePulleyCentreMovesLAndHAsOneUndoStep)
{
    const Geometry before = model->design().geometry;
    const int steps = model->undoStack()->count();
    const QPoint from = canvas->handleViewPos(DesignCanvas::Handle::PulleyCentre);
    const QPoint to = from + QPoint(30, -20); // right and up on screen

    drag(canvas->viewport(), from, to);

    const Geometry &g = model->design().geometry;
    const double tol = 1.0 / ppm / 1000.0; // one pixel, in metres
    EXPECT_NEAR(g.l, before.l + 30 / ppm / 1000.0, tol);
    EXPECT_NEAR(g.h, before.h + 20 / ppm / 1000.0, tol) << "screen up is +y in the design frame";
    EXPECT_DOUBLE_EQ(g.rA, before.rA);
    EXPECT_DOUBLE_EQ(g.rB, before.rB);
    EXPECT_EQ(model->undoStack()->count(), steps + 1) << "a drag is one undo step";
    EXPECT_NEAR(spin(ParameterPanel::L)->value(), g.l * 1000, 0.006);
    EXPECT_NEAR(spin(ParameterPanel::H)->value(), g.h * 1000, 0.006);
    EXPECT_TRUE(window->isWindowModified());
    EXPECT_TRUE(window->windowTitle().contains(QStringLiteral("[*]")));
}

TEST_F(DesignWorkspaceTest, DraggingTheLeverTipSetsRadiusAndStartAngleFromThePointer)
{
    const QPoint from = canvas->handleViewPos(DesignCanvas::Handle::LeverTip);
    const QPoint to = from + QPoint(-25, -15);
    const Eigen::Vector2d target = designPointAt(to) + (model->analysis().startPose.tip - designPointAt(from));

    drag(canvas->viewport(), from, to);

    const double tol = 1.5 / ppm / 1000.0;
    EXPECT_NEAR(model->design().geometry.rA, target.norm(), tol);
    ASSERT_TRUE(model->state().document.thetaA0.has_value()) << "dragging the tip chooses the start angle";
    EXPECT_NEAR(*model->state().document.thetaA0, std::atan2(target.y(), target.x()), tol / target.norm());
    EXPECT_NEAR(model->analysis().thetaA0, *model->state().document.thetaA0, 1e-12);
    EXPECT_NEAR(spin(ParameterPanel::RA)->value(), model->design().geometry.rA * 1000, 0.006);
    EXPECT_NEAR(spin(ParameterPanel::StartAngle)->value(), *model->state().document.thetaA0 * 180 / std::numbers::pi, 0.006);
    EXPECT_FALSE(window->design()->parameterPanel()->optimalStartBox()->isChecked());
}

TEST_F(DesignWorkspaceTest, ShiftDragOfTheLeverTipChangesOnlyTheRadius)
{
    const double theta0 = model->analysis().thetaA0;
    const QPoint from = canvas->handleViewPos(DesignCanvas::Handle::LeverTip);
    // Outwards along the lever, plus a sideways component that must be ignored for the angle.
    const QPoint to = from + QPoint(-6, -40);

    drag(canvas->viewport(), from, to, Qt::ShiftModifier);

    const Eigen::Vector2d target = designPointAt(to) + (model->analysis().startPose.tip - designPointAt(from));
    EXPECT_FALSE(model->state().document.thetaA0.has_value()) << "the start angle still follows the optimum";
    EXPECT_GT(model->design().geometry.rA, 0.1126);
    EXPECT_NEAR(model->design().geometry.rA, designPointAt(to).norm(), 2.0 / ppm / 1000.0);
    (void)target;
    (void)theta0;
}

TEST_F(DesignWorkspaceTest, ControlDragOfTheLeverTipChangesOnlyTheStartAngle)
{
    const double rA = model->design().geometry.rA;
    const QPoint from = canvas->handleViewPos(DesignCanvas::Handle::LeverTip);
    const QPoint to = from + QPoint(-40, 10);

    drag(canvas->viewport(), from, to, Qt::ControlModifier);

    EXPECT_DOUBLE_EQ(model->design().geometry.rA, rA);
    ASSERT_TRUE(model->state().document.thetaA0.has_value());
    const Eigen::Vector2d p = designPointAt(to);
    EXPECT_NEAR(*model->state().document.thetaA0, std::atan2(p.y(), p.x()), 0.01);
    EXPECT_GT(*model->state().document.thetaA0, std::numbers::pi / 2) << "dragged to the left: a larger θ_A0";
}

TEST_F(DesignWorkspaceTest, DraggingThePulleyRimSetsRB)
{
    const QPoint from = canvas->handleViewPos(DesignCanvas::Handle::PulleyRim);
    const QPoint to = from + QPoint(-12, -12); // outwards (the rim handle sits up-left)
    const Eigen::Vector2d grab = designPointAt(from);
    const Eigen::Vector2d handle = model->design().geometry.pulleyCentre()
                                   + model->design().geometry.rB * Eigen::Vector2d(-std::sqrt(0.5), std::sqrt(0.5));
    const Eigen::Vector2d target = designPointAt(to) + (handle - grab);
    const Eigen::Vector2d centre = model->design().geometry.pulleyCentre();

    drag(canvas->viewport(), from, to);

    EXPECT_NEAR(model->design().geometry.rB, (target - centre).norm(), 1e-9);
    EXPECT_GT(model->design().geometry.rB, 0.008);
    EXPECT_NEAR(spin(ParameterPanel::RB)->value(), model->design().geometry.rB * 1000, 0.006);
}

TEST_F(DesignWorkspaceTest, EditingASpinBoxMovesTheCanvas)
{
    const QPoint before = canvas->handleViewPos(DesignCanvas::Handle::PulleyCentre);
    const double scale = canvas->pixelsPerMm();
    QDoubleSpinBox *l = spin(ParameterPanel::L);
    l->setFocus();
    l->selectAll();
    QTest::keyClicks(l, QStringLiteral("20"));
    QTest::keyClick(l, Qt::Key_Return);

    EXPECT_DOUBLE_EQ(model->design().geometry.l, 0.020);
    const QPoint after = canvas->handleViewPos(DesignCanvas::Handle::PulleyCentre);
    if (canvas->pixelsPerMm() == scale) { // auto-fit may reframe; compare in design units then
        EXPECT_NEAR(after.x() - before.x(), (20 - 6.9) * scale, 1.5);
    }
    EXPECT_NEAR(designPointAt(after).x(), 0.020, 1.0 / canvas->pixelsPerMm() / 1000);
}

TEST_F(DesignWorkspaceTest, UndoAndRedoRestoreExactly)
{
    const DesignState initial = model->state();
    drag(canvas->viewport(), canvas->handleViewPos(DesignCanvas::Handle::PulleyCentre),
         canvas->handleViewPos(DesignCanvas::Handle::PulleyCentre) + QPoint(17, 9));
    drag(canvas->viewport(), canvas->handleViewPos(DesignCanvas::Handle::LeverTip),
         canvas->handleViewPos(DesignCanvas::Handle::LeverTip) + QPoint(-11, 3));
    QDoubleSpinBox *g = spin(ParameterPanel::Gamma);
    g->selectAll();
    QTest::keyClicks(g, QStringLiteral("0.05"));
    QTest::keyClick(g, Qt::Key_Return);
    const DesignState edited = model->state();
    ASSERT_NE(edited, initial);
    ASSERT_EQ(model->undoStack()->count(), 3);

    for (int i = 0; i < 3; ++i)
        model->undoStack()->undo();
    EXPECT_EQ(model->state(), initial) << "undo restores the state bit for bit";
    EXPECT_FALSE(window->isWindowModified());
    EXPECT_NEAR(spin(ParameterPanel::L)->value(), 6.9, 1e-9);
    for (int i = 0; i < 3; ++i)
        model->undoStack()->redo();
    EXPECT_EQ(model->state(), edited);
    EXPECT_DOUBLE_EQ(spin(ParameterPanel::Gamma)->value(), 0.05);
}

TEST_F(DesignWorkspaceTest, ADragBackToTheStartLeavesNoUndoStep)
{
    const QPoint from = canvas->handleViewPos(DesignCanvas::Handle::PulleyCentre);
    QTest::mousePress(canvas->viewport(), Qt::LeftButton, {}, from);
    moveWith(canvas->viewport(), from + QPoint(20, 0), {});
    moveWith(canvas->viewport(), from, {});
    QTest::mouseRelease(canvas->viewport(), Qt::LeftButton, {}, from);
    EXPECT_EQ(model->undoStack()->count(), 0);
}

TEST_F(DesignWorkspaceTest, InfeasiblePoseIsReportedNotDrawnAsNaN)
{
    // Pull the pulley onto the lever tip: the tip ends inside the pulley.
    QDoubleSpinBox *h = spin(ParameterPanel::H);
    h->selectAll();
    QTest::keyClicks(h, QStringLiteral("112"));
    QTest::keyClick(h, Qt::Key_Return);
    QDoubleSpinBox *l = spin(ParameterPanel::L);
    l->selectAll();
    QTest::keyClicks(l, QStringLiteral("0"));
    QTest::keyClick(l, Qt::Key_Return);
    // Start where the tip is in the pulley (other start angles of the range are still usable).
    QDoubleSpinBox *start = spin(ParameterPanel::StartAngle);
    start->selectAll();
    QTest::keyClicks(start, QStringLiteral("90"));
    QTest::keyClick(start, Qt::Key_Return);
    QApplication::processEvents();

    EXPECT_FALSE(canvas->warningText().isEmpty());
    EXPECT_FALSE(model->analysis().problem().isEmpty());
    for (QLabel *label : {window->design()->cosPhiLabel(), window->design()->strokeLabel(), window->design()->costLabel()})
        EXPECT_FALSE(containsNan(label->text())) << label->text().toStdString();
    EXPECT_FALSE(containsNan(window->findChild<QLabel *>(QStringLiteral("resultLabel"))->text()));
    // And it recovers: undo brings back a feasible design.
    model->undoStack()->undo();
    model->undoStack()->undo();
    model->undoStack()->undo();
    EXPECT_TRUE(canvas->warningText().isEmpty());
}

TEST_F(DesignWorkspaceTest, PlotsFollowTheDesign)
{
    PlotWidget *family = window->design()->plots()->familyPlot();
    const QList<QPointF> before = family->seriesData(0);
    ASSERT_GT(before.size(), 10);
    for (const QPointF &p : before) {
        EXPECT_GT(p.y(), 0.0);
        EXPECT_LE(p.y(), 1.0);
    }
    drag(canvas->viewport(), canvas->handleViewPos(DesignCanvas::Handle::PulleyCentre),
         canvas->handleViewPos(DesignCanvas::Handle::PulleyCentre) + QPoint(25, 0));
    EXPECT_NE(family->seriesData(0), before) << "the Fig. 5 curves follow a drag";
}

TEST_F(DesignWorkspaceTest, StrokePreviewMovesTheLeverToTheEndOfTheStroke)
{
    const DesignAnalysis &a = model->analysis();
    window->design()->strokePreview()->setFraction(1.0);
    ASSERT_TRUE(canvas->previewAngle().has_value());
    EXPECT_NEAR(*canvas->previewAngle(), a.thetaA0 + a.stroke.deltaThetaA, 1e-12);
    window->design()->strokePreview()->setFraction(0.0);
    EXPECT_FALSE(canvas->previewAngle().has_value());
}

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

TEST_F(DesignWorkspaceTest, SaveAndOpenRoundTrip)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("hand.json"));
    drag(canvas->viewport(), canvas->handleViewPos(DesignCanvas::Handle::LeverTip),
         canvas->handleViewPos(DesignCanvas::Handle::LeverTip) + QPoint(-9, -4));
    const DesignState edited = model->state();
    savePath = path;

    ASSERT_TRUE(window->design()->save()); // no file yet: Save asks for a path (injected)
    EXPECT_FALSE(window->isWindowModified());
    EXPECT_TRUE(window->windowTitle().startsWith(QStringLiteral("hand.json")));

    window->design()->newDocument();
    ASSERT_NE(model->state(), edited);
    ASSERT_TRUE(window->design()->openFile(path));
    EXPECT_EQ(model->state().document.design, edited.document.design);
    EXPECT_EQ(model->state().document.thetaA0, edited.document.thetaA0) << "the chosen start angle is kept in the file";
    EXPECT_EQ(model->filePath(), path);
    EXPECT_TRUE(messages.isEmpty());
}

TEST_F(DesignWorkspaceTest, MalformedFileShowsTheCoreMessageAndLeavesTheDesignUntouched)
{
    drag(canvas->viewport(), canvas->handleViewPos(DesignCanvas::Handle::PulleyCentre),
         canvas->handleViewPos(DesignCanvas::Handle::PulleyCentre) + QPoint(10, 0));
    const DesignState before = model->state();
    const int steps = model->undoStack()->count();
    QTemporaryDir dir;
    for (const QByteArray &bytes : {QByteArray("{ this is not json"),
                                    QByteArray(R"({"format":"dextra-design","version":1,"R_A":-0.1})")}) {
        const QString path = dir.filePath(QStringLiteral("bad.json"));
        QFile f(path);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(bytes);
        f.close();
        messages.clear();

        EXPECT_FALSE(window->design()->openFile(path));

        ASSERT_EQ(messages.size(), 1);
        const QString coreMessage = loadDesignDocument(path).errorString();
        ASSERT_FALSE(coreMessage.isEmpty());
        EXPECT_TRUE(messages.front().contains(coreMessage)) << messages.front().toStdString();
        EXPECT_EQ(model->state(), before);
        EXPECT_EQ(model->undoStack()->count(), steps);
        EXPECT_TRUE(window->isWindowModified());
    }
}

TEST_F(DesignWorkspaceTest, ClosingAsksBeforeLosingChanges)
{
    drag(canvas->viewport(), canvas->handleViewPos(DesignCanvas::Handle::PulleyRim),
         canvas->handleViewPos(DesignCanvas::Handle::PulleyRim) + QPoint(-5, -5));
    saveAnswer = QMessageBox::Cancel;
    EXPECT_FALSE(window->close());
    EXPECT_TRUE(window->isVisible());
    saveAnswer = QMessageBox::Discard;
    EXPECT_TRUE(window->close());
}

TEST_F(DesignWorkspaceTest, CompareShowsTheReferenceAndRatios)
{
    QTest::mouseClick(window->design()->comparePanel()->pinButton(), Qt::LeftButton);
    ASSERT_TRUE(model->hasReference());
    QDoubleSpinBox *ra = spin(ParameterPanel::RA);
    ra->selectAll();
    QTest::keyClicks(ra, QStringLiteral("58.6"));
    QTest::keyClick(ra, Qt::Key_Return);
    QTableWidget *table = window->design()->comparePanel()->table();
    EXPECT_EQ(table->item(0, 0)->text(), units::mm(0.1126, 2));
    EXPECT_EQ(table->item(0, 1)->text(), units::mm(0.0586, 2));
    EXPECT_EQ(table->item(0, 2)->text(), units::number(0.0586 / 0.1126, 3));
    EXPECT_FALSE(containsNan(table->item(2, 2)->text()));
    EXPECT_TRUE(window->design()->plots()->familyPlot()->seriesData(AnalysisPlots::kSpread).size() > 1)
        << "the reference curve is overlaid";
}

TEST_F(DesignWorkspaceTest, ExportsWriteFiles)
{
    QTemporaryDir dir;
    const auto sizeOf = [](const QString &p) { return QFileInfo(p).size(); };
    ASSERT_TRUE(window->design()->exportTrajectoryCsv(dir.filePath(QStringLiteral("t.csv"))));
    ASSERT_TRUE(window->design()->exportSweepCsv(dir.filePath(QStringLiteral("s.csv"))));
    ASSERT_TRUE(window->design()->exportCanvasPng(dir.filePath(QStringLiteral("c.png"))));
    ASSERT_TRUE(window->design()->exportCanvasSvg(dir.filePath(QStringLiteral("c.svg"))));
    ASSERT_TRUE(window->design()->exportPlotPng(DesignWorkspace::Plot::Family, dir.filePath(QStringLiteral("p.png")),
                                                QSize(800, 500)));
    ASSERT_TRUE(window->design()->exportFirmwareHeader(dir.filePath(QStringLiteral("f.h"))))
        << messages.join(QLatin1Char('\n')).toStdString();
    for (const char *name : {"t.csv", "s.csv", "c.png", "c.svg", "p.png", "f.h"})
        EXPECT_GT(sizeOf(dir.filePath(QString::fromLatin1(name))), 100) << name;
    QFile svg(dir.filePath(QStringLiteral("c.svg")));
    ASSERT_TRUE(svg.open(QIODevice::ReadOnly));
    EXPECT_TRUE(svg.readAll().contains("<svg"));
}

TEST_F(DesignWorkspaceTest, WheelZoomsAboutThePointer)
{
    const QPoint at = canvas->handleViewPos(DesignCanvas::Handle::PulleyCentre);
    const Eigen::Vector2d under = designPointAt(at);
    const double before = canvas->pixelsPerMm();
    QWheelEvent wheel(QPointF(at), QPointF(canvas->viewport()->mapToGlobal(at)), QPoint(), QPoint(0, 120),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(canvas->viewport(), &wheel);
    EXPECT_NEAR(canvas->pixelsPerMm(), before * 1.2, 1e-9);
    EXPECT_NEAR((designPointAt(at) - under).norm(), 0, 2.0 / canvas->pixelsPerMm() / 1000)
        << "the point under the pointer stays put";
}

TEST_F(DesignWorkspaceTest, DraggingThePulleyOntoTheLeverShowsTheCoreReasonAndStaysUsable)
{
    // The lever stays at its start angle (at the optimum it would turn away from the pulley).
    QTest::mouseClick(window->design()->parameterPanel()->optimalStartBox(), Qt::LeftButton);
    ASSERT_TRUE(model->state().document.thetaA0.has_value());
    const int steps = model->undoStack()->count();
    const QPoint tip = canvas->handleViewPos(DesignCanvas::Handle::LeverTip);
    drag(canvas->viewport(), canvas->handleViewPos(DesignCanvas::Handle::PulleyCentre), tip);

    EXPECT_FALSE(canvas->warningText().isEmpty()) << "tip inside the pulley is reported";
    EXPECT_EQ(canvas->warningText(), model->analysis().problem()) << "the core's reason, verbatim";
    for (int f = 0; f < ParameterPanel::DoubleFieldCount; ++f)
        EXPECT_TRUE(std::isfinite(spin(ParameterPanel::Field(f))->value()));
    EXPECT_FALSE(containsNan(window->design()->strokePreview()->findChild<QLabel *>(QStringLiteral("previewReadout"))->text()));
    // Dragging on out of it works: the canvas did not lock up.
    drag(canvas->viewport(), canvas->handleViewPos(DesignCanvas::Handle::PulleyCentre), tip + QPoint(60, -60));
    EXPECT_EQ(model->undoStack()->count(), steps + 2);
}

TEST_F(DesignWorkspaceTest, DraggingTheBackgroundPansWithoutEditing)
{
    const QPoint before = canvas->handleViewPos(DesignCanvas::Handle::PulleyCentre);
    const QPoint empty(canvas->viewport()->width() - 30, canvas->viewport()->height() / 2);
    ASSERT_EQ(canvas->handleAt(empty), DesignCanvas::Handle::None);
    drag(canvas->viewport(), empty, empty + QPoint(-40, 25));
    EXPECT_EQ(canvas->handleViewPos(DesignCanvas::Handle::PulleyCentre), before + QPoint(-40, 25));
    EXPECT_EQ(model->undoStack()->count(), 0);
}

TEST_F(DesignWorkspaceTest, HoverShowsThePointerPositionAndHighlightsHandles)
{
    const QPoint at = canvas->handleViewPos(DesignCanvas::Handle::PulleyCentre);
    QMouseEvent move(QEvent::MouseMove, QPointF(at), QPointF(canvas->viewport()->mapToGlobal(at)), Qt::NoButton,
                     Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(canvas->viewport(), &move);
    EXPECT_EQ(canvas->hoveredHandle(), DesignCanvas::Handle::PulleyCentre);
    const Eigen::Vector2d p = designPointAt(at);
    EXPECT_EQ(window->design()->pointerLabel()->text(),
              DesignWorkspace::tr("x %1  y %2").arg(units::mm(p.x(), 1), units::mm(p.y(), 1)));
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

TEST_F(DesignWorkspaceTest, DroppingAFileOpensIt)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("dropped.json"));
    DesignDocument doc = model->state().document;
    doc.design.geometry.rA = 0.0586;
    ASSERT_TRUE(saveDesignDocument(doc, path).ok());
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(path)});
    const QPoint at = window->rect().center();
    QDragEnterEvent enter(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(window.get(), &enter);
    EXPECT_TRUE(enter.isAccepted());
    QDropEvent drop(QPointF(at), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(window.get(), &drop);
    EXPECT_DOUBLE_EQ(model->design().geometry.rA, 0.0586);
    EXPECT_EQ(model->filePath(), path);
}

TEST_F(DesignWorkspaceTest, SavedFilesAreRecentAndTheLayoutIsRemembered)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("recent.json"));
    ASSERT_TRUE(window->design()->saveTo(path));
    EXPECT_EQ(settings::value(settings::kRecentFiles).toStringList().value(0), QFileInfo(path).absoluteFilePath());
    EXPECT_EQ(settings::value(settings::kLastFolder).toString(), QFileInfo(path).absolutePath());

    auto *plotsDock = window->findChild<QDockWidget *>(QStringLiteral("plotsDock"));
    ASSERT_NE(plotsDock, nullptr);
    plotsDock->hide();
    window->design()->setAngleUnit(AngleUnit::Radians);
    ASSERT_TRUE(window->close());

    MainWindow second;
    second.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&second));
    EXPECT_TRUE(second.findChild<QDockWidget *>(QStringLiteral("plotsDock"))->isHidden());
    EXPECT_EQ(second.design()->angleUnit(), AngleUnit::Radians);
    // Restore the defaults for the other tests.
    second.findChild<QDockWidget *>(QStringLiteral("plotsDock"))->show();
    second.design()->setAngleUnit(AngleUnit::Degrees);
    second.close();
}

TEST_F(DesignWorkspaceTest, RadiansShowEverywhere)
{
    window->design()->setAngleUnit(AngleUnit::Radians);
    EXPECT_NEAR(spin(ParameterPanel::StartAngle)->value(), model->analysis().thetaA0, 1e-4);
    EXPECT_TRUE(window->design()->strokeLabel()->text().contains(QStringLiteral("rad")));
    QDoubleSpinBox *tmin = spin(ParameterPanel::ThetaMin);
    tmin->selectAll();
    QTest::keyClicks(tmin, QStringLiteral("1.6"));
    QTest::keyClick(tmin, Qt::Key_Return);
    EXPECT_DOUBLE_EQ(model->design().thetaMin, 1.6);
    window->design()->setAngleUnit(AngleUnit::Degrees);
}

TEST_F(DesignWorkspaceTest, PlayRunsTheStrokeToItsEnd)
{
    StrokePreview *preview = window->design()->strokePreview();
    auto *slowdown = preview->findChild<QSpinBox *>();
    ASSERT_NE(slowdown, nullptr);
    slowdown->setValue(2); // 2 × the predicted motion time
    QTest::mouseClick(preview->playButton(), Qt::LeftButton);
    EXPECT_TRUE(preview->isPlaying());
    QElapsedTimer clock;
    clock.start();
    while (preview->isPlaying() && clock.elapsed() < 3000)
        QTest::qWait(10);
    EXPECT_FALSE(preview->isPlaying());
    EXPECT_DOUBLE_EQ(preview->fraction(), 1.0);
    ASSERT_TRUE(canvas->previewAngle().has_value());
    EXPECT_NEAR(*canvas->previewAngle(), model->analysis().thetaA0 + model->analysis().stroke.deltaThetaA, 1e-12);
}

TEST_F(DesignWorkspaceTest, AnotherWorkspaceTabHidesTheDesignDocks)
{
    // The hook the Control workspace plugs into.
    auto *control = new QLabel(QStringLiteral("control"));
    const int index = window->addWorkspace(control, QStringLiteral("Control"));
    auto *plotsDock = window->findChild<QDockWidget *>(QStringLiteral("plotsDock"));
    ASSERT_TRUE(plotsDock->isVisible());
    window->workspaces()->setCurrentIndex(index);
    EXPECT_FALSE(plotsDock->isVisible());
    window->workspaces()->setCurrentIndex(0);
    EXPECT_TRUE(plotsDock->isVisible());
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

TEST_F(DesignWorkspaceTest, RandomDragsNeverShowNaNAndUndoAllTheWayBack)
{
    // Seeded: any failure reproduces. Handles are thrown anywhere on the canvas, including
    // onto each other and onto the motor axis.
    std::mt19937 rng(20240603);
    const DesignState initial = model->state();
    const QRect area = canvas->viewport()->rect().adjusted(5, 5, -5, -5);
    std::uniform_int_distribution<int> x(area.left(), area.right()), y(area.top(), area.bottom()), pick(0, 2),
        mod(0, 2);
    const DesignCanvas::Handle handles[] = {DesignCanvas::Handle::PulleyCentre, DesignCanvas::Handle::LeverTip,
                                            DesignCanvas::Handle::PulleyRim};
    const Qt::KeyboardModifiers mods[] = {Qt::NoModifier, Qt::ShiftModifier, Qt::ControlModifier};
    int drags = 0;
    for (int i = 0; i < 60; ++i) {
        canvas->fitToView(); // keep the handles reachable
        const QPoint from = canvas->handleViewPos(handles[pick(rng)]);
        if (!area.contains(from) || canvas->handleAt(from) == DesignCanvas::Handle::None)
            continue;
        drag(canvas->viewport(), from, QPoint(x(rng), y(rng)), mods[mod(rng)]);
        ++drags;
        for (QLabel *label : {window->design()->cosPhiLabel(), window->design()->strokeLabel(), window->design()->costLabel()})
            ASSERT_FALSE(containsNan(label->text())) << label->text().toStdString();
        for (int f = 0; f < ParameterPanel::DoubleFieldCount; ++f)
            ASSERT_TRUE(std::isfinite(spin(ParameterPanel::Field(f))->value()));
        const Pose &p = model->analysis().startPose;
        ASSERT_TRUE(std::isfinite(p.cosPhi) && p.tip.allFinite() && p.exit.allFinite());
    }
    EXPECT_GT(drags, 20);
    while (model->undoStack()->canUndo())
        model->undoStack()->undo();
    EXPECT_EQ(model->state(), initial);
}

TEST_F(DesignWorkspaceTest, ClosingOnAnotherWorkspaceKeepsTheDesignDockLayout)
{
    const int index = window->addWorkspace(new QLabel(QStringLiteral("control")), QStringLiteral("Control"));
    window->workspaces()->setCurrentIndex(index);
    ASSERT_TRUE(window->close());
    MainWindow second;
    second.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&second));
    EXPECT_TRUE(second.findChild<QDockWidget *>(QStringLiteral("plotsDock"))->isVisible());
    EXPECT_TRUE(second.findChild<QDockWidget *>(QStringLiteral("parametersDock"))->isVisible());
    second.close();
}

TEST_F(DesignWorkspaceTest, TypingAStartAngleTurnsTheLeverOnTheCanvas)
{
    QDoubleSpinBox *theta = spin(ParameterPanel::StartAngle);
    theta->selectAll();
    QTest::keyClicks(theta, QStringLiteral("120"));
    QTest::keyClick(theta, Qt::Key_Return);

    ASSERT_TRUE(model->state().document.thetaA0.has_value());
    const double t = 120.0 * std::numbers::pi / 180.0;
    EXPECT_DOUBLE_EQ(*model->state().document.thetaA0, t);
    const double rA = model->design().geometry.rA;
    const QPoint expected = canvas->mapFromScene(DesignCanvas::toScene({rA * std::cos(t), rA * std::sin(t)}));
    EXPECT_EQ(canvas->handleViewPos(DesignCanvas::Handle::LeverTip), expected);
    // Back to the optimum with the check box.
    QTest::mouseClick(window->design()->parameterPanel()->optimalStartBox(), Qt::LeftButton);
    EXPECT_FALSE(model->state().document.thetaA0.has_value());
    EXPECT_NEAR(model->analysis().thetaA0, model->analysis().sweep.best.thetaA0, 1e-15);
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

TEST_F(DesignWorkspaceTest, CompareAtEqualCosPhi0ReproducesTableIV)
{
    // Table IV (docs/model.md §4): the built hand against R_A = 58.6 mm, both where cos φ0 = 0.96;
    // the smaller lever then needs Δθ_A = 0.5409 rad.
    QTest::mouseClick(window->design()->comparePanel()->pinButton(), Qt::LeftButton);
    QDoubleSpinBox *ra = spin(ParameterPanel::RA);
    ra->selectAll();
    QTest::keyClicks(ra, QStringLiteral("58.6"));
    QTest::keyClick(ra, Qt::Key_Return);
    window->design()->setAngleUnit(AngleUnit::Radians);
    QTest::mouseClick(window->design()->comparePanel()->matchBox(), Qt::LeftButton);
    ASSERT_TRUE(window->design()->comparePanel()->matchBox()->isChecked());

    QTableWidget *table = window->design()->comparePanel()->table();
    EXPECT_EQ(table->item(1, 1)->text(), units::number(0.96, 4));
    EXPECT_EQ(table->item(2, 1)->text(), units::angle(0.5409, AngleUnit::Radians));
    window->design()->setAngleUnit(AngleUnit::Degrees);
}

namespace {

/// Darkest grey level (0 black … 255 white) in `rect` of `image`.
int darkestIn(const QImage &image, const QRect &rect)
{
    int darkest = 255;
    const QRect r = rect.intersected(image.rect());
    for (int y = r.top(); y <= r.bottom(); ++y)
        for (int x = r.left(); x <= r.right(); ++x)
            darkest = std::min(darkest, qGray(image.pixel(x, y)));
    return darkest;
}

/// A number written with more than three decimals ("1.58119", "0,0123456").
bool hasLongNumber(const QString &s)
{
    static const QRegularExpression longNumber(QStringLiteral("\\d[.,]\\d{4,}"));
    return s.contains(longNumber);
}

void typeInto(QDoubleSpinBox *box, const QString &text)
{
    box->setFocus();
    box->selectAll();
    QTest::keyClicks(box, text);
    QTest::keyClick(box, Qt::Key_Return);
    QApplication::processEvents();
}

} // namespace

TEST_F(DesignWorkspaceTest, CanvasPngDrawsItsLabelsAtTheImageScale)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("c.png"));
    ASSERT_TRUE(window->design()->exportCanvasPng(path));
    const QImage image(path);
    const QSize view = canvas->viewport()->size();
    ASSERT_EQ(image.size(), view * 2);
    // "grid: mm" sits in the top-right corner of the view; in the 2× image it must be in the
    // top-right corner too, not half-way across (where a 1× layout puts it).
    QFont small = canvas->font();
    small.setPointSizeF(small.pointSizeF() * 0.85);
    const int textWidth = QFontMetrics(small).horizontalAdvance(DesignCanvas::tr("grid: mm"));
    const QRect corner(image.width() - 2 * (textWidth + 12), 0, 2 * (textWidth + 12), 2 * (QFontMetrics(small).height() + 8));
    EXPECT_LT(darkestIn(image, corner), 0xb0) << "no label in the top-right corner of the 2× image";
    // The mm labels along the bottom edge are in the bottom strip.
    const QRect bottom(0, image.height() - 2 * (QFontMetrics(small).height() + 8), image.width(), 2 * (QFontMetrics(small).height() + 8));
    EXPECT_LT(darkestIn(image, bottom), 0xb0) << "no mm label along the bottom of the 2× image";
}

TEST_F(DesignWorkspaceTest, CanvasSvgIsTrueScaleInMillimetresWithoutHandles)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("c.svg"));
    ASSERT_TRUE(window->design()->exportCanvasSvg(path));
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QString svg = QString::fromUtf8(file.readAll());
    const QRegularExpressionMatch size =
        QRegularExpression(QStringLiteral("<svg width=\"([0-9.]+)mm\" height=\"([0-9.]+)mm\"")).match(svg);
    ASSERT_TRUE(size.hasMatch()) << svg.left(400).toStdString();
    const QRegularExpressionMatch box =
        QRegularExpression(QStringLiteral("viewBox=\"([-0-9.e]+) ([-0-9.e]+) ([-0-9.e]+) ([-0-9.e]+)\"")).match(svg);
    ASSERT_TRUE(box.hasMatch());
    const double widthMm = size.captured(1).toDouble(), heightMm = size.captured(2).toDouble();
    const QRectF viewBox(box.captured(1).toDouble(), box.captured(2).toDouble(), box.captured(3).toDouble(),
                         box.captured(4).toDouble());
    // One user unit is one millimetre: the size in mm equals the view box.
    EXPECT_NEAR(widthMm, viewBox.width(), 1e-3 * widthMm);
    EXPECT_NEAR(heightMm, viewBox.height(), 1e-3 * heightMm);
    // The box frames the mechanism in millimetres: motor axis and pulley centre inside it.
    const Geometry &g = model->design().geometry;
    EXPECT_TRUE(viewBox.contains(QPointF(0, 0)));
    EXPECT_TRUE(viewBox.contains(QPointF(units::toMm(g.l), -units::toMm(g.h))));
    EXPECT_GT(viewBox.height(), units::toMm(g.h)) << "the whole height of the mechanism";
    EXPECT_LT(viewBox.height(), 2 * units::toMm(g.h)) << "and not the canvas' window onto it";
    EXPECT_FALSE(svg.contains(QStringLiteral("#1971c2"), Qt::CaseInsensitive)) << "drag handles are not exported";
}

TEST_F(DesignWorkspaceTest, EachPlotExportsTheChartAloneAtTheChosenSize)
{
    QTemporaryDir dir;
    const QString png = dir.filePath(QStringLiteral("family.png"));
    ASSERT_TRUE(window->design()->exportPlotPng(DesignWorkspace::Plot::Family, png, QSize(1200, 700)));
    const QImage image(png);
    EXPECT_EQ(image.size(), QSize(1200, 700));
    // The chart fills the image: its background reaches the corners (no spin box, no splitter).
    EXPECT_GT(qGray(image.pixel(2, 2)), 0xf0);
    const QString svgPath = dir.filePath(QStringLiteral("cost.svg"));
    ASSERT_TRUE(window->design()->exportPlotSvg(DesignWorkspace::Plot::Cost, svgPath));
    QFile svg(svgPath);
    ASSERT_TRUE(svg.open(QIODevice::ReadOnly));
    const QByteArray bytes = svg.readAll();
    EXPECT_TRUE(bytes.contains("<svg"));
    EXPECT_TRUE(bytes.contains(AnalysisPlots::tr("Cost J over the start angle").toUtf8()));
    EXPECT_FALSE(bytes.contains(AnalysisPlots::tr("Threshold cos φ").toUtf8()));
    EXPECT_FALSE(window->design()->exportPlotPng(DesignWorkspace::Plot::Range, dir.filePath(QStringLiteral("no/x.png")),
                                                 QSize(400, 300)));
    EXPECT_FALSE(QFileInfo::exists(dir.filePath(QStringLiteral("no/x.png"))));
}

TEST_F(DesignWorkspaceTest, InfeasibilityIsExplainedInTheUsersUnitsClearOfThePulley)
{
    // Pull the pulley onto the lever tip: the tip ends inside the pulley.
    typeInto(spin(ParameterPanel::H), QStringLiteral("112"));
    typeInto(spin(ParameterPanel::L), QStringLiteral("0"));
    typeInto(spin(ParameterPanel::StartAngle), QStringLiteral("90"));
    const QString reason = canvas->warningText();
    ASSERT_FALSE(reason.isEmpty());
    EXPECT_TRUE(reason.contains(QStringLiteral("mm"))) << reason.toStdString();
    EXPECT_FALSE(reason.contains(QStringLiteral(" m "))) << reason.toStdString();
    EXPECT_FALSE(reason.contains(QStringLiteral("rad"))) << reason.toStdString();
    EXPECT_FALSE(hasLongNumber(reason)) << reason.toStdString();
    window->design()->setAngleUnit(AngleUnit::Radians);
    EXPECT_TRUE(canvas->warningText().contains(QStringLiteral("rad")) || !canvas->warningText().contains(QStringLiteral("°")))
        << canvas->warningText().toStdString();
    window->design()->setAngleUnit(AngleUnit::Degrees);

    // The box leaves the pulley visible.
    const Geometry &g = model->design().geometry;
    const QRect pulley = canvas->mapFromScene(QRectF(DesignCanvas::toScene(g.pulleyCentre()) - QPointF(units::toMm(g.rB), units::toMm(g.rB)),
                                                     QSizeF(2 * units::toMm(g.rB), 2 * units::toMm(g.rB))))
                             .boundingRect();
    EXPECT_FALSE(canvas->warningRect().intersects(pulley));
    EXPECT_LE(canvas->warningRect().width(), canvas->viewport()->width() / 2);

    // The status bar's copy stops before the pointer read-out, cut to fit.
    QLabel *status = window->design()->problemLabel();
    QLabel *pointer = window->design()->pointerLabel();
    QApplication::processEvents();
    EXPECT_FALSE(status->text().isEmpty());
    EXPECT_EQ(status->toolTip(), reason);
    EXPECT_LE(status->mapTo(window.get(), QPoint(status->width(), 0)).x(), pointer->mapTo(window.get(), QPoint(0, 0)).x());
    EXPECT_LE(status->fontMetrics().horizontalAdvance(status->text()), status->width());

    // An infeasible stroke has no Δθ_A or J: dashes, not zeros.
    const QString result = window->findChild<QLabel *>(QStringLiteral("resultLabel"))->text();
    EXPECT_TRUE(result.contains(QStringLiteral("Δθ_A —"))) << result.toStdString();
    EXPECT_TRUE(result.contains(QStringLiteral("J —"))) << result.toStdString();
}

TEST_F(DesignWorkspaceTest, ChartsWithNothingFeasibleSayWhyInsteadOfEmptyAxes)
{
    typeInto(spin(ParameterPanel::TargetPull), QStringLiteral("500"));
    ASSERT_FALSE(model->analysis().sweep.feasible());
    for (PlotWidget *plot : {window->design()->plots()->familyPlot(), window->design()->plots()->costPlot(),
                             window->design()->plots()->rangePlot()}) {
        EXPECT_FALSE(plot->message().isEmpty()) << plot->objectName().toStdString();
        EXPECT_TRUE(plot->message().contains(QStringLiteral("mm"))) << plot->message().toStdString();
        EXPECT_FALSE(plot->axesVisible()) << plot->objectName().toStdString();
    }
    model->undoStack()->undo();
    for (PlotWidget *plot : {window->design()->plots()->familyPlot(), window->design()->plots()->costPlot()}) {
        EXPECT_TRUE(plot->message().isEmpty());
        EXPECT_TRUE(plot->axesVisible());
    }
}

TEST_F(DesignWorkspaceTest, ViewsRefitAfterOptimiseAndUndoOnNiceTicks)
{
    PlotWidget *cost = window->design()->plots()->costPlot();
    const auto initialRange = cost->yRange();
    DesignOptimizationResult r;
    r.algorithm = QStringLiteral("test");
    r.optimized = model->design();
    r.optimized.geometry.h = 0.45; // far above the current frame
    r.optimized.geometry.l = 0.2;
    r.optimized.geometry.rA = 0.3;
    r.feasible = true;
    window->design()->applyOptimization(r);
    QApplication::processEvents();
    const QRect view = canvas->viewport()->rect();
    EXPECT_TRUE(view.contains(canvas->handleViewPos(DesignCanvas::Handle::PulleyCentre))) << "the pulley is in sight";
    EXPECT_TRUE(view.contains(canvas->handleViewPos(DesignCanvas::Handle::LeverTip)));

    model->undoStack()->undo();
    QApplication::processEvents();
    EXPECT_TRUE(view.contains(canvas->handleViewPos(DesignCanvas::Handle::PulleyCentre)));
    EXPECT_DOUBLE_EQ(cost->yRange().first, initialRange.first) << "no axis stretched by the undone state";
    EXPECT_DOUBLE_EQ(cost->yRange().second, initialRange.second);
    for (PlotWidget *plot : {cost, window->design()->plots()->rangePlot(), window->design()->plots()->familyPlot()}) {
        const double step = plot->yTickInterval();
        const double mantissa = step / std::pow(10.0, std::floor(std::log10(step)));
        EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 5) < 1e-9)
            << plot->objectName().toStdString() << " ticks every " << step;
        const double x = plot->xTickInterval();
        const double xm = x / std::pow(10.0, std::floor(std::log10(x)));
        EXPECT_TRUE(std::abs(xm - 1) < 1e-9 || std::abs(xm - 2) < 1e-9 || std::abs(xm - 5) < 1e-9) << x;
    }
}

TEST_F(DesignWorkspaceTest, CompareSaysSoWhenOneDesignCannotStartAtTheCosPhi0)
{
    QTest::mouseClick(window->design()->comparePanel()->pinButton(), Qt::LeftButton);
    // A start-angle range of 1°: cos φ0 stays near its value at 90° and never falls to 0.5.
    typeInto(spin(ParameterPanel::ThetaMax), QStringLiteral("91"));
    ComparePanel *compare = window->design()->comparePanel();
    compare->matchValueBox()->setValue(0.5);
    QTest::mouseClick(compare->matchBox(), Qt::LeftButton);
    ASSERT_TRUE(compare->matchBox()->isChecked());
    QTableWidget *table = compare->table();
    EXPECT_EQ(table->item(1, 1)->text(), ComparePanel::tr("unreachable"));
    EXPECT_EQ(table->item(2, 1)->text(), ComparePanel::tr("unreachable"));
    EXPECT_EQ(table->item(1, 2)->text(), QStringLiteral("—"));
}

TEST_F(DesignWorkspaceTest, OutOfRangeValuesAreRefusedWithTheLimitNeverChanged)
{
    QDoubleSpinBox *ra = spin(ParameterPanel::RA);
    const double before = model->design().geometry.rA;
    typeInto(ra, QStringLiteral("-5"));
    EXPECT_DOUBLE_EQ(model->design().geometry.rA, before) << "not 5 mm";
    QString refusal = window->design()->parameterPanel()->refusal();
    EXPECT_TRUE(refusal.contains(QStringLiteral("R_A"))) << refusal.toStdString();
    EXPECT_TRUE(refusal.contains(ra->textFromValue(ra->minimum()))) << refusal.toStdString();
    EXPECT_EQ(model->undoStack()->count(), 0);

    typeInto(ra, QStringLiteral("99999999"));
    EXPECT_DOUBLE_EQ(model->design().geometry.rA, before) << "not 9999 mm";
    refusal = window->design()->parameterPanel()->refusal();
    EXPECT_TRUE(refusal.contains(ra->textFromValue(ra->maximum()))) << refusal.toStdString();
    EXPECT_EQ(model->undoStack()->count(), 0);

    typeInto(ra, QStringLiteral("100"));
    EXPECT_NEAR(model->design().geometry.rA, 0.1, 1e-12);
    EXPECT_TRUE(window->design()->parameterPanel()->refusal().isEmpty());
}

TEST_F(DesignWorkspaceTest, TheBuiltInDesignIsCalledByItsName)
{
    EXPECT_EQ(window->design()->documentName(), DesignWorkspace::tr("Table III (built-in)"));
    EXPECT_TRUE(window->windowTitle().contains(DesignWorkspace::tr("Table III (built-in)")));
}

TEST_F(DesignWorkspaceTest, DraggingThePulleyAtTheOptimumVisiblyMovesTheStartAngle)
{
    ASSERT_FALSE(model->state().document.thetaA0.has_value());
    const double theta0 = model->analysis().thetaA0;
    const QPoint tip = canvas->handleViewPos(DesignCanvas::Handle::LeverTip);
    EXPECT_TRUE(canvas->handleReadout(DesignCanvas::Handle::PulleyCentre).contains(QStringLiteral("θ_A0")));
    const QPoint from = canvas->handleViewPos(DesignCanvas::Handle::PulleyCentre);
    drag(canvas->viewport(), from, from + QPoint(-40, 20));
    EXPECT_GT(std::abs(model->analysis().thetaA0 - theta0), 0.01) << "the optimal start angle follows the pulley";
    EXPECT_GT(QLineF(tip, canvas->handleViewPos(DesignCanvas::Handle::LeverTip)).length(), 5)
        << "and the lever drawn at it moves";
    EXPECT_TRUE(canvas->handleReadout(DesignCanvas::Handle::PulleyCentre)
                    .contains(units::angle(model->analysis().thetaA0, AngleUnit::Degrees)));
}

namespace {

/// Counts the events of some types each watched widget receives.
class EventCounter : public QObject
{
public:
    explicit EventCounter(QSet<QEvent::Type> types)
        : m_types(std::move(types))
    {
    }
    QHash<QObject *, int> counts;
    bool eventFilter(QObject *o, QEvent *e) override
    {
        if (m_types.contains(e->type()))
            ++counts[o];
        return false;
    }

private:
    QSet<QEvent::Type> m_types;
};

} // namespace

TEST_F(DesignWorkspaceTest, DraggingLaysOutNothingAndRepaintsOnlyWhatChanged)
{
    // The read-outs change on every move: their text must not lay out the status bar, the docks
    // or the main window again, and boxes whose value stays must not repaint.
    QWidget *vp = canvas->viewport();
    const QPoint from = canvas->handleViewPos(DesignCanvas::Handle::PulleyCentre);
    QTest::mousePress(vp, Qt::LeftButton, {}, from);
    moveWith(vp, from + QPoint(3, 0), {});
    QApplication::processEvents();

    EventCounter layouts({QEvent::LayoutRequest});
    EventCounter paints({QEvent::Paint});
    auto *dock = window->findChild<QDockWidget *>(QStringLiteral("previewDock"));
    ASSERT_NE(dock, nullptr);
    QWidget *watchedLayouts[] = {window.get(), window->statusBar(), dock, window->design()->parameterPanel()};
    for (QWidget *w : watchedLayouts)
        w->installEventFilter(&layouts);
    QDoubleSpinBox *unchanged = spin(ParameterPanel::RA);
    unchanged->installEventFilter(&paints);
    vp->installEventFilter(&paints);
    const QString before = window->design()->pointerLabel()->text();
    for (int i = 1; i <= 10; ++i) {
        moveWith(vp, from + QPoint(3 + 2 * i, i), {});
        QApplication::processEvents();
        QApplication::processEvents();
    }
    QTest::mouseRelease(vp, Qt::LeftButton, {}, from + QPoint(23, 10));

    EXPECT_NE(window->design()->pointerLabel()->text(), before) << "the read-outs did change";
    EXPECT_GE(paints.counts.value(vp), 10) << "the canvas repainted on every move";
    for (QWidget *w : watchedLayouts)
        EXPECT_EQ(layouts.counts.value(w), 0) << w->metaObject()->className() << " laid out again";
    EXPECT_EQ(paints.counts.value(unchanged), 0) << "R_A did not change, its box must not repaint";
}

TEST_F(DesignWorkspaceTest, ReadoutsGrowForLongerTextAndStaySelectable)
{
    QLabel *result = window->findChild<QLabel *>(QStringLiteral("resultLabel"));
    ASSERT_NE(result, nullptr);
    QApplication::processEvents();
    EXPECT_EQ(result->geometry(), result->parentWidget()->rect());

    // A status read-out wider than before: it grows, and does not shrink back for a short text.
    QLabel *pointer = window->design()->pointerLabel();
    pointer->setText(QStringLiteral("x 123456789.0 mm  y 123456789.0 mm  (a long read-out)"));
    QApplication::processEvents();
    QApplication::processEvents();
    EXPECT_GE(pointer->width(), pointer->sizeHint().width());
    const int wide = pointer->width();
    pointer->setText(QStringLiteral("x 1 mm"));
    QApplication::processEvents();
    EXPECT_EQ(pointer->width(), wide);

    // Selectable while the pointer is over the numbers, as before.
    EXPECT_EQ(result->textInteractionFlags(), Qt::NoTextInteraction);
    QTest::mouseMove(result, result->rect().center());
    QEvent enter(QEvent::Enter);
    QApplication::sendEvent(result, &enter);
    EXPECT_TRUE(result->textInteractionFlags().testFlag(Qt::TextSelectableByMouse));
    QEvent leave(QEvent::Leave);
    QApplication::sendEvent(result, &leave);
    EXPECT_EQ(result->textInteractionFlags(), Qt::NoTextInteraction);
}

namespace {

/// A pixel within `radius` of `at` in the canvas as drawn that is close to `colour`.
bool drawnNear(DesignCanvas *canvas, QPoint at, const QColor &colour, int radius = 2)
{
    const QImage image = canvas->viewport()->grab().toImage();
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx) {
            const QPoint p = at + QPoint(dx, dy);
            if (!image.rect().contains(p))
                continue;
            const QColor c = image.pixelColor(p);
            if (std::abs(c.red() - colour.red()) < 40 && std::abs(c.green() - colour.green()) < 40
                && std::abs(c.blue() - colour.blue()) < 40)
                return true;
        }
    return false;
}

} // namespace

TEST_F(DesignWorkspaceTest, OptimumLineAndChordExplainTheClosedForm)
{
    QLabel *line = window->findChild<QLabel *>(QStringLiteral("optimumLabel"));
    ASSERT_NE(line, nullptr);
    const AnalyticOptimum o = model->analysis().sweep.analytic;
    ASSERT_TRUE(o.applies) << o.reason.toStdString();
    EXPECT_EQ(line->text().count(QLatin1Char('\n')), 1) << line->text().toStdString();
    EXPECT_TRUE(line->text().contains(QStringLiteral("2·asin(ΔL/2R_A)")));
    EXPECT_TRUE(line->text().contains(units::angle(o.deltaThetaA, AngleUnit::Degrees))) << line->text().toStdString();
    EXPECT_TRUE(line->text().contains(units::number(o.cosPhi, 4)));

    // The chord is the core's: from the tip at θ_A0* to the tip at θ_A0* + Δθ_A*. The optimum is
    // shown, so it starts at the lever tip drawn and ends at the end-of-stroke tip.
    QGraphicsPathItem *chord = canvas->optimumChordItem();
    ASSERT_TRUE(chord->isVisible());
    ASSERT_EQ(chord->path().elementCount(), 2);
    EXPECT_EQ(QPointF(chord->path().elementAt(0)), DesignCanvas::toScene(o.tipStart));
    EXPECT_EQ(QPointF(chord->path().elementAt(1)), DesignCanvas::toScene(o.tipEnd));
    const QPoint startOnScreen = canvas->mapFromScene(DesignCanvas::toScene(o.tipStart));
    EXPECT_LE(QLineF(startOnScreen, canvas->handleViewPos(DesignCanvas::Handle::LeverTip)).length(), 2.0);
    EXPECT_NEAR((model->analysis().samples.back().pose.tip - o.tipEnd).norm(), 0, 1e-9);
    EXPECT_FALSE(canvas->optimumChordLabel().isEmpty());
    // And it is on screen: a quarter of the way along (clear of the label at its middle).
    const QPoint quarter = canvas->mapFromScene(DesignCanvas::toScene(0.75 * o.tipStart + 0.25 * o.tipEnd));
    EXPECT_TRUE(drawnNear(canvas, quarter, QColor(0x0c, 0x85, 0x99)));

    // θ_min above θ_A0*: the closed form says which bound binds, in as many lines, and the
    // chord goes.
    const QSize size = line->size();
    typeInto(spin(ParameterPanel::ThetaMin), QStringLiteral("100"));
    const AnalyticOptimum bound = model->analysis().sweep.analytic;
    ASSERT_EQ(bound.binding, AnalyticOptimum::Binding::StartAngleRange) << bound.reason.toStdString();
    EXPECT_TRUE(line->text().startsWith(QStringLiteral("Optimum on a bound: start-angle range")))
        << line->text().toStdString();
    EXPECT_TRUE(line->text().contains(QStringLiteral("θ_min")));
    EXPECT_EQ(line->text().count(QLatin1Char('\n')), 1);
    EXPECT_FALSE(chord->isVisible());
    EXPECT_TRUE(canvas->optimumChordLabel().isEmpty());
    EXPECT_TRUE(line->toolTip().contains(bound.reason));
    EXPECT_FALSE(containsNan(line->text()));
    QApplication::processEvents();
    EXPECT_EQ(line->size(), size);

    // Undo brings the range, the closed form and the chord back.
    QTest::keyClick(window.get(), Qt::Key_Z, Qt::ControlModifier);
    QApplication::processEvents();
    EXPECT_TRUE(model->analysis().sweep.analytic.applies);
    EXPECT_TRUE(chord->isVisible());
}

TEST_F(DesignWorkspaceTest, DraggingAcrossTheClosedFormsLimitLaysOutNothing)
{
    // The pulley dragged to the right: θ_A0* falls below θ_min = 90° on the way (near L = 19 mm),
    // so the optimum line changes from the formula to "on a bound" mid-drag. The label keeps its
    // size and the panel is not laid out again (the last attempt grew it from 284×112 to 458×98).
    QLabel *line = window->findChild<QLabel *>(QStringLiteral("optimumLabel"));
    ASSERT_NE(line, nullptr);
    QWidget *vp = canvas->viewport();
    const QPoint from = canvas->handleViewPos(DesignCanvas::Handle::PulleyCentre);
    QTest::mousePress(vp, Qt::LeftButton, {}, from);
    moveWith(vp, from + QPoint(2, 0), {});
    QApplication::processEvents();
    ASSERT_TRUE(model->analysis().sweep.analytic.applies);

    EventCounter layouts({QEvent::LayoutRequest});
    QWidget *panel = window->design()->parameterPanel();
    for (QWidget *w : {static_cast<QWidget *>(window.get()), panel})
        w->installEventFilter(&layouts);
    const QSize size = line->size();
    const int right = int(std::lround((40.0 - 6.9) * ppm)); // to L ≈ 40 mm
    bool sawApplying = false, sawBound = false;
    constexpr int kSteps = 12;
    for (int i = 1; i <= kSteps; ++i) {
        moveWith(vp, from + QPoint(2 + right * i / kSteps, 0), {});
        QApplication::processEvents();
        QApplication::processEvents();
        const bool applies = model->analysis().sweep.analytic.applies;
        sawApplying = sawApplying || applies;
        sawBound = sawBound || !applies;
        EXPECT_EQ(canvas->optimumChordItem()->isVisible(), applies);
        EXPECT_EQ(line->size(), size) << "step " << i << ": " << line->text().toStdString();
    }
    QTest::mouseRelease(vp, Qt::LeftButton, {}, from + QPoint(2 + right, 0));
    EXPECT_GT(model->design().geometry.l, 0.03);
    EXPECT_TRUE(sawApplying);
    EXPECT_TRUE(sawBound);
    EXPECT_EQ(layouts.counts.value(panel), 0) << "the parameter panel laid out again";
    EXPECT_EQ(layouts.counts.value(window.get()), 0) << "the window laid out again";
}

TEST_F(DesignWorkspaceTest, ServoAndFingerLoadAreUndoableEditsAndTheStrokeShowsTheLoadPrediction)
{
    ParameterPanel *panel = window->design()->parameterPanel();
    QLabel *load = window->findChild<QLabel *>(QStringLiteral("loadResultLabel"));
    ASSERT_NE(load, nullptr);
    const DesignState initial = model->state();
    const QString oneFinger = load->text();
    EXPECT_EQ(oneFinger.count(QLatin1Char('\n')), 1) << oneFinger.toStdString(); // two fixed lines
    EXPECT_TRUE(oneFinger.contains(QStringLiteral("closes"))) << oneFinger.toStdString();
    EXPECT_FALSE(containsNan(oneFinger));
    const double oneFingerTime = model->analysis().load.flexionTime;
    EXPECT_GT(oneFingerTime, 0);

    // The tension plot shows required below available along the whole stroke.
    TensionPlot *tension = window->design()->tensionPlot();
    const QList<QPointF> required = tension->plot()->seriesData(tension->requiredSeries());
    const QList<QPointF> available = tension->plot()->seriesData(tension->availableSeries());
    ASSERT_FALSE(required.isEmpty());
    ASSERT_EQ(required.size(), available.size());
    for (qsizetype i = 0; i < required.size(); ++i)
        EXPECT_LT(required[i].y(), available[i].y());

    // Finger set by keyboard: the next preset is motor 1's index + middle.
    QComboBox *fingers = panel->fingerSetBox();
    fingers->setFocus();
    QTest::keyClick(fingers, Qt::Key_Down);
    EXPECT_EQ(model->design().load, FingerLoad::builtHandMotor(0));
    EXPECT_EQ(model->undoStack()->count(), 1);
    EXPECT_GT(model->analysis().load.flexionTime, oneFingerTime) << "two fingers flex slower";
    EXPECT_EQ(load->text().count(QLatin1Char('\n')), 1);

    // Another servo: its rated supply replaces the 12 V it cannot take.
    QComboBox *servo = panel->servoBox();
    servo->setFocus();
    QTest::keyClick(servo, Qt::Key_Down);
    EXPECT_EQ(model->design().servoModel, QStringLiteral("STS3215-7.4V"));
    EXPECT_DOUBLE_EQ(model->design().supplyVoltage, 7.4);
    EXPECT_EQ(model->undoStack()->count(), 2);

    QDoubleSpinBox *volts = panel->voltageBox();
    volts->setFocus();
    volts->selectAll();
    QTest::keyClicks(volts, QStringLiteral("8"));
    QTest::keyClick(volts, Qt::Key_Return);
    EXPECT_DOUBLE_EQ(model->design().supplyVoltage, 8.0);

    QDoubleSpinBox *mu = panel->frictionBox();
    mu->setFocus();
    mu->selectAll();
    QTest::keyClicks(mu, QStringLiteral("0.3"));
    QTest::keyClick(mu, Qt::Key_Return);
    EXPECT_DOUBLE_EQ(model->design().load.friction, 0.3);
    ASSERT_EQ(model->undoStack()->count(), 4);
    EXPECT_EQ(load->text().count(QLatin1Char('\n')), 1);
    EXPECT_FALSE(containsNan(load->text()));

    for (int i = 0; i < 4; ++i)
        model->undoStack()->undo();
    EXPECT_EQ(model->state(), initial) << "undo restores the servo and the load exactly";
    EXPECT_EQ(servo->currentData().toString(), QStringLiteral("ST3025"));
    EXPECT_EQ(load->text(), oneFinger);
}
