// SPDX-License-Identifier: GPL-3.0-or-later
// The views of the analysis beside the canvas: the plots follow the design and refit on nice ticks,
// the closed-form optimum's line and chord, the stroke preview played to its end.
#include "design/analysisplots.h"
#include "design/designcanvas.h"
#include "design/designmodel.h"
#include "design/parameterpanel.h"
#include "design/strokepreview.h"
#include "common/plotwidget.h"
#include "designworkspacefixture.h"
#include "waitfor.h"

#include <QGraphicsPathItem>
#include <QImage>
#include <QLabel>
#include <QLineF>
#include <QPushButton>
#include <QSpinBox>
#include <QToolButton>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <cmath>

using namespace dextra;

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

TEST_F(DesignWorkspaceTest, StrokePreviewMovesTheLeverToTheEndOfTheStroke)
{
    const DesignAnalysis &a = model->analysis();
    window->design()->strokePreview()->setFraction(1.0);
    ASSERT_TRUE(canvas->previewAngle().has_value());
    EXPECT_NEAR(*canvas->previewAngle(), a.thetaA0 + a.stroke.deltaThetaA, 1e-12);
    window->design()->strokePreview()->setFraction(0.0);
    EXPECT_FALSE(canvas->previewAngle().has_value());
}

TEST_F(DesignWorkspaceTest, PlayRunsTheStrokeToItsEnd)
{
    StrokePreview *preview = window->design()->strokePreview();
    auto *slowdown = preview->findChild<QSpinBox *>();
    ASSERT_NE(slowdown, nullptr);
    slowdown->setValue(2); // 2 × the predicted motion time
    QTest::mouseClick(preview->playButton(), Qt::LeftButton);
    EXPECT_TRUE(preview->isPlaying());
    // About a tenth of a second at 2×; the bound only matters when something is broken.
    EXPECT_TRUE(waitFor([&] { return !preview->isPlaying(); }, 30000));
    EXPECT_DOUBLE_EQ(preview->fraction(), 1.0);
    ASSERT_TRUE(canvas->previewAngle().has_value());
    EXPECT_NEAR(*canvas->previewAngle(), model->analysis().thetaA0 + model->analysis().stroke.deltaThetaA, 1e-12);
}
