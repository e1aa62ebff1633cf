// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/design/exports.h"
#include "dextra/design/operatingpoint.h"

#include <QRegularExpression>

#include <gtest/gtest.h>

#include <numbers>

using namespace dextra;

TEST(Exports, TrajectoryCsvHasHeaderUnitsAndOneRowPerSample)
{
    const Design d;
    const Stroke s = evaluateStroke(d, std::numbers::pi / 2);
    auto samples = sampleTrajectory(d, s.thetaA0, s.deltaThetaA, 0.05);
    ASSERT_TRUE(samples.ok());
    const QStringList lines = QString::fromUtf8(trajectoryCsv(d, s, samples.value())).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    ASSERT_EQ(lines.size(), 2 + 1 + int(samples->size()));
    EXPECT_TRUE(lines[0].startsWith(QStringLiteral("# dextra-design R_A=0.1126 m")));
    EXPECT_TRUE(lines[2].startsWith(QStringLiteral("delta_theta_a_rad,theta_a_rad,")));
    const QStringList last = lines.last().split(QLatin1Char(','));
    ASSERT_EQ(last.size(), 12);
    EXPECT_NEAR(last[8].toDouble(), d.targetPull, 1e-9); // pulled_m at the end
    EXPECT_FALSE(lines.join(QLatin1Char(' ')).contains(QStringLiteral("nan")));
}

TEST(Exports, SweepCsvMarksTheBestRowAndQuotesReasons)
{
    Design d;
    d.candidates = 7;
    d.thetaMin = 0.3; // low start angles: the tip swings into the pulley
    d.thetaMax = 2.6;
    d.minClearance = 0.001;
    auto r = sweep(d);
    ASSERT_TRUE(r.ok());
    const QStringList lines = QString::fromUtf8(sweepCsv(r.value())).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    ASSERT_EQ(lines.size(), 2 + 7);
    int best = 0;
    for (int i = 2; i < lines.size(); ++i)
        best += lines[i].contains(QRegularExpression(QStringLiteral(",1,1,\"\"$"))) ? 1 : 0;
    EXPECT_EQ(best, 1);
    EXPECT_TRUE(lines[2].contains(QStringLiteral(",0,0,\""))); // the first candidate is infeasible, reason quoted
}

TEST(Exports, FirmwareHeaderHasBothMotorsInStepsAtTheFilesStartAngle)
{
    DesignDocument doc; // default calibrations: step 2048 ↔ π/2, motor 2 mirrored
    doc.thetaA0 = std::numbers::pi / 2;
    auto op = operatingPoint(doc);
    ASSERT_TRUE(op.ok()) << op.errorString().toStdString();
    EXPECT_FALSE(op->optimum);
    EXPECT_DOUBLE_EQ(op->stroke.thetaA0, std::numbers::pi / 2);
    const QString text = QString::fromUtf8(firmwareHeader(doc, *op));
    // Extension at π/2 is the reference step; flexion = 2048 ± round((0.280013 + 0.15)/(2π/4096)) = ±280.
    EXPECT_TRUE(text.contains(QStringLiteral("#define DEXTRA_MOTOR1_EXTENSION 2048\n")));
    EXPECT_TRUE(text.contains(QStringLiteral("#define DEXTRA_MOTOR1_FLEXION 2328\n")));
    EXPECT_TRUE(text.contains(QStringLiteral("#define DEXTRA_MOTOR2_EXTENSION 2048\n")));
    EXPECT_TRUE(text.contains(QStringLiteral("#define DEXTRA_MOTOR2_FLEXION 1768\n")));
    EXPECT_TRUE(text.contains(QStringLiteral("#pragma once")));
}

TEST(Exports, NoOperatingPointForPositionsOutsideSoftLimitsOrAnInfeasibleStroke)
{
    // The firmware header is written from an operating point: a pose outside a motor's soft
    // limits has none, so it can be exported no more than sent to the bus.
    DesignDocument doc;
    doc.thetaA0 = std::numbers::pi / 2;
    doc.motors = {MotorCalibration::defaultFor(0), MotorCalibration::defaultFor(1)};
    doc.motors[0].maxStep = 2200;
    auto op = operatingPoint(doc);
    ASSERT_FALSE(op.ok());
    EXPECT_TRUE(op.errorString().contains(QStringLiteral("flexion goal 2328 for servo 1 outside its soft limits 0…2200")))
        << op.errorString().toStdString();
    DesignDocument far;
    far.thetaA0 = 0.1; // below θ_min: the stroke is infeasible
    EXPECT_FALSE(operatingPoint(far).ok());
}
