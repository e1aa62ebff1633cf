// SPDX-License-Identifier: GPL-3.0-or-later
// Designs that cannot work: the core's reason shown on the canvas in the user's units, clear of the
// pulley, in the status bar and on the charts, never a NaN, and the workspace stays usable.
#include "design/analysisplots.h"
#include "design/designcanvas.h"
#include "design/designmodel.h"
#include "design/parameterpanel.h"
#include "design/strokepreview.h"
#include "common/plotwidget.h"
#include "designworkspacefixture.h"

#include <QCheckBox>
#include <QLabel>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <cmath>

using namespace dextra;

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

namespace {

/// A number written with more than three decimals ("1.58119", "0,0123456").
bool hasLongNumber(const QString &s)
{
    static const QRegularExpression longNumber(QStringLiteral("\\d[.,]\\d{4,}"));
    return s.contains(longNumber);
}

} // namespace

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
