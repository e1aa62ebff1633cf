// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/common/servounits.h"
#include "dextra/design/loadprediction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace dextra;

TEST(Servo, StepsAndAnglesRoundTripBothDirections)
{
    for (int motor : {0, 1}) {
        const MotorCalibration c = MotorCalibration::defaultFor(motor);
        EXPECT_DOUBLE_EQ(c.stepToTheta(2048), std::numbers::pi / 2);
        for (int step = 0; step < kStepsPerTurn; step += 7)
            EXPECT_EQ(c.thetaToStep(c.stepToTheta(step)), step);
    }
    // Mirrored motors: flexing (θ_A growing) counts steps up on motor 1 and down on motor 2.
    EXPECT_GT(MotorCalibration::defaultFor(0).thetaToStep(1.8), 2048);
    EXPECT_LT(MotorCalibration::defaultFor(1).thetaToStep(1.8), 2048);
}

TEST(Servo, PublishedFirmwarePositionsMapToTheDocumentedAngles)
{
    // docs/model.md §5.3: the firmware's extension positions are θ_A0 ≈ 1.782 (motor 1), ≈ 1.747 (motor 2).
    const double m1 = 2047 + 2047 * (0.11 + 0.0662 + 0.035) / std::numbers::pi;
    const double m2 = 2047 - 2047 * (0.11 + 0.0662) / std::numbers::pi;
    EXPECT_NEAR(MotorCalibration::defaultFor(0).stepToTheta(m1), 1.782, 0.002);
    EXPECT_NEAR(MotorCalibration::defaultFor(1).stepToTheta(m2), 1.747, 0.002);
}

TEST(Servo, CalibrationValidation)
{
    MotorCalibration c;
    EXPECT_TRUE(c.validate().ok());
    c.direction = 0;
    EXPECT_TRUE(c.validate().errorString().contains(QStringLiteral("direction")));
    c = {};
    c.minStep = 3000;
    c.maxStep = 100;
    EXPECT_FALSE(c.validate().ok());
    c = {};
    EXPECT_TRUE(c.withinLimits(0) && c.withinLimits(4095));
    c.maxStep = 2500;
    EXPECT_FALSE(c.withinLimits(2501));
}

TEST(Servo, TheDesignsServoIsTheBuiltHandsST3025At12V)
{
    // The one copy of the datasheet speed (servolibrary.cpp): 60° in 0.12 s, used by the load
    // model, the simulator, the feedback check and the URDF joint limit alike.
    const Result<ServoSpec> servo = designServo(Design{});
    ASSERT_TRUE(servo) << servo.errorString().toStdString();
    EXPECT_EQ(servo->model, QStringLiteral("ST3025"));
    EXPECT_NEAR(servo->noLoadSpeed, 8.7266, 1e-4);
    EXPECT_DOUBLE_EQ(servo->latency, 0.018);
}
