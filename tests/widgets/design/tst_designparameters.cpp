// SPDX-License-Identifier: GPL-3.0-or-later
// The Design workspace's parameter panel: the built-in design, typed values that move the canvas,
// values out of range refused, angles in radians, the servo and finger load, undo and redo.
#include "design/designcanvas.h"
#include "design/designmodel.h"
#include "design/parameterpanel.h"
#include "design/tensionplot.h"
#include "common/plotwidget.h"
#include "designworkspacefixture.h"

#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace dextra;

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
