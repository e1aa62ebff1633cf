// SPDX-License-Identifier: GPL-3.0-or-later
// The hand's operating point: the stroke at the chosen start angle (or the optimum) and each
// motor's poses, the one answer every user of the design takes.
#include "dextra/design/designfile.h"
#include "dextra/design/operatingpoint.h"
#include "dextra/design/stroke.h"
#include "dextra/design/sweep.h"

#include <QJsonObject>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace dextra;

TEST(OperatingPoint, PosesAreTheStrokeThroughEachMotorsCalibration)
{
    auto op = operatingPoint(DesignDocument{});
    ASSERT_TRUE(op) << op.errorString().toStdString();
    const auto cals = handMotors(DesignDocument{});
    ASSERT_EQ(op->poses.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(op->poses[i].id, int(i) + 1);
        EXPECT_EQ(op->poses[i].extension, cals[i].thetaToStep(op->stroke.thetaA0));
        EXPECT_EQ(op->poses[i].flexion, cals[i].thetaToStep(op->stroke.thetaA0 + op->stroke.deltaThetaA + op->overFlex));
    }
    EXPECT_DOUBLE_EQ(op->overFlex, kDefaultOverFlex);
    // Motor 2 is mirrored: flexion lowers its step.
    EXPECT_GT(op->poses[0].flexion, op->poses[0].extension);
    EXPECT_LT(op->poses[1].flexion, op->poses[1].extension);
}

TEST(OperatingPoint, StartsAtTheFilesAngleAnOverrideOrElseTheOptimum)
{
    DesignDocument doc;
    const auto swept = sweep(doc.design);
    ASSERT_TRUE(swept && swept->feasible());
    auto optimum = operatingPoint(doc);
    ASSERT_TRUE(optimum);
    EXPECT_TRUE(optimum->optimum);
    EXPECT_DOUBLE_EQ(optimum->stroke.thetaA0, swept->best.thetaA0);

    doc.thetaA0 = swept->best.thetaA0 + 0.05; // dragged off the optimum
    auto chosen = operatingPoint(doc);
    ASSERT_TRUE(chosen) << chosen.errorString().toStdString();
    EXPECT_FALSE(chosen->optimum);
    EXPECT_DOUBLE_EQ(chosen->stroke.thetaA0, *doc.thetaA0);
    EXPECT_NE(chosen->poses[0].extension, optimum->poses[0].extension);
    // The caller's angle wins over the file's; the sweep the caller has is not repeated.
    OperatingPointOverrides o;
    o.thetaA0 = std::numbers::pi / 2;
    auto given = operatingPoint(doc, o, &swept.value());
    ASSERT_TRUE(given);
    EXPECT_DOUBLE_EQ(given->stroke.thetaA0, std::numbers::pi / 2);
    o.thetaA0 = std::nan("");
    EXPECT_FALSE(operatingPoint(doc, o));
}

TEST(OperatingPoint, APoseOutsideTheSoftLimitsIsRefusedWithTheNumbers)
{
    DesignDocument doc;
    doc.motors = {MotorCalibration::defaultFor(0), MotorCalibration::defaultFor(1)};
    doc.motors[0].maxStep = 2100; // flexion of motor 1 lies beyond
    auto p = operatingPoint(doc);
    ASSERT_FALSE(p);
    const QString e = p.errorString();
    EXPECT_TRUE(e.contains(QLatin1String("servo 1")) && e.contains(QLatin1String("2100"))) << e.toStdString();
    OperatingPointOverrides o;
    o.overFlex = -1;
    EXPECT_FALSE(operatingPoint(DesignDocument{}, o));
    // One motor given: the other is the built hand's default, never a copy of the first.
    doc.motors = {MotorCalibration::defaultFor(1)};
    auto same = operatingPoint(doc);
    ASSERT_FALSE(same);
    EXPECT_TRUE(same.errorString().contains(QLatin1String("both use servo ID 2"))) << same.errorString().toStdString();
}

TEST(OperatingPoint, HandMotorsAreAlwaysTheTwoMotorsOfTheHand)
{
    DesignDocument doc;
    EXPECT_EQ(handMotors(doc).size(), 2u);
    doc.motors = {MotorCalibration::defaultFor(0)};
    doc.motors[0].minStep = 100;
    const auto two = handMotors(doc);
    ASSERT_EQ(two.size(), 2u);
    EXPECT_EQ(two[0].minStep, 100);
    EXPECT_EQ(two[1], MotorCalibration::defaultFor(1));
}

TEST(DesignFile, TheStartAngleIsAKeyOfTheFormatAndTheStudiosOldPlaceIsRead)
{
    DesignDocument doc;
    doc.thetaA0 = 1.8;
    const QByteArray bytes = serializeDesignDocument(doc);
    EXPECT_TRUE(bytes.contains("\"theta_a0\": 1.8"));
    auto back = parseDesignDocument(bytes);
    ASSERT_TRUE(back);
    EXPECT_EQ(*back, doc);
    // Without the key: the optimum, and nothing is written.
    EXPECT_FALSE(serializeDesignDocument(DesignDocument{}).contains("theta_a0"));
    // Files the studio saved before carry it in its own section: read as theta_a0, and the
    // section goes when nothing else is in it.
    DesignDocument old;
    old.extra.insert(QStringLiteral("studio"), QJsonObject{{QStringLiteral("theta_A0"), 1.7}});
    auto migrated = parseDesignDocument(serializeDesignDocument(old));
    ASSERT_TRUE(migrated);
    ASSERT_TRUE(migrated->thetaA0);
    EXPECT_DOUBLE_EQ(*migrated->thetaA0, 1.7);
    EXPECT_FALSE(migrated->extra.contains(QStringLiteral("studio")));
    // A non-finite or non-number start angle is refused with its field.
    auto bad = parseDesignDocument(QByteArray(bytes).replace("\"theta_a0\": 1.8", "\"theta_a0\": \"far\""));
    ASSERT_FALSE(bad);
    EXPECT_TRUE(bad.errorString().startsWith(QLatin1String("theta_a0:"))) << bad.errorString().toStdString();
}
