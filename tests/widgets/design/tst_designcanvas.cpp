// SPDX-License-Identifier: GPL-3.0-or-later
// The Design canvas driven with the mouse: each handle dragged (with Shift and Ctrl too) is one
// undo step that follows the pointer; the background pans, the wheel zooms, hovering reads out.
#include "design/designcanvas.h"
#include "design/designmodel.h"
#include "design/parameterpanel.h"
#include "designworkspacefixture.h"

#include <QCheckBox>
#include <QLabel>
#include <QLineF>
#include <QUndoStack>
#include <QWheelEvent>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

using namespace dextra;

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

TEST_F(DesignWorkspaceTest, ADragBackToTheStartLeavesNoUndoStep)
{
    const QPoint from = canvas->handleViewPos(DesignCanvas::Handle::PulleyCentre);
    QTest::mousePress(canvas->viewport(), Qt::LeftButton, {}, from);
    moveWith(canvas->viewport(), from + QPoint(20, 0), {});
    moveWith(canvas->viewport(), from, {});
    QTest::mouseRelease(canvas->viewport(), Qt::LeftButton, {}, from);
    EXPECT_EQ(model->undoStack()->count(), 0);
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

TEST_F(DesignWorkspaceTest, DraggingTheBackgroundPansWithoutEditing)
{
    const QPoint before = canvas->handleViewPos(DesignCanvas::Handle::PulleyCentre);
    const QPoint empty(canvas->viewport()->width() - 30, canvas->viewport()->height() / 2);
    ASSERT_EQ(canvas->handleAt(empty), DesignCanvas::Handle::None);
    drag(canvas->viewport(), empty, empty + QPoint(-40, 25));
    EXPECT_EQ(canvas->handleViewPos(DesignCanvas::Handle::PulleyCentre), before + QPoint(-40, 25));
    EXPECT_EQ(model->undoStack()->count(), 0);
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
