// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/bus/stsprotocol.h"
#include "dextra/interop/lerobot.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <gtest/gtest.h>

using namespace dextra;
using namespace dextra::interop;
using dextra::sts::encodeSignMagnitude;
using dextra::sts::kOffsetSignBit;

namespace {

DesignDocument twoMotors()
{
    DesignDocument doc;
    MotorCalibration m1 = MotorCalibration::defaultFor(0);
    m1.minStep = 1800;
    m1.maxStep = 2900;
    MotorCalibration m2 = MotorCalibration::defaultFor(1);
    m2.stepRef = 2100;
    m2.thetaRef = 1.63;
    m2.minStep = 1200;
    m2.maxStep = 2300;
    doc.motors = {m1, m2};
    return doc;
}

// An SO-101-style file as LeRobot writes it (draccus, indent 4), for the two ids of the hand.
const QByteArray kLeRobotFile = R"({
    "index_middle": {
        "id": 1,
        "drive_mode": 0,
        "homing_offset": -1365,
        "range_min": 746,
        "range_max": 3477
    },
    "ring_little_thumb": {
        "id": 2,
        "drive_mode": 1,
        "homing_offset": 512,
        "range_min": 1000,
        "range_max": 3000
    }
}
)";

QString importError(const QByteArray &json, const DesignDocument &doc = twoMotors())
{
    Result<DesignDocument> r = importLeRobotCalibration(doc, json);
    EXPECT_FALSE(r) << "accepted: " << json.toStdString();
    return r ? QString() : r.errorString();
}

QByteArray withField(const char *field, const QJsonValue &value)
{
    QJsonObject file = QJsonDocument::fromJson(kLeRobotFile).object();
    QJsonObject m = file.value(QLatin1String("index_middle")).toObject();
    if (value.isUndefined())
        m.remove(QLatin1String(field));
    else
        m.insert(QLatin1String(field), value);
    file.insert(QLatin1String("index_middle"), m);
    return QJsonDocument(file).toJson();
}

} // namespace

TEST(LeRobot, ExportHasExactlyTheFiveIntegerFieldsInLeRobotsOrder)
{
    Result<QByteArray> out = leRobotCalibration(twoMotors());
    ASSERT_TRUE(out) << out.errorString().toStdString();
    const QJsonObject file = QJsonDocument::fromJson(out.value()).object();
    ASSERT_EQ(file.keys(), (QStringList{QStringLiteral("index_middle"), QStringLiteral("ring_little_thumb")}));
    const QJsonObject m2 = file.value(QLatin1String("ring_little_thumb")).toObject();
    EXPECT_EQ(m2.size(), 5);
    EXPECT_EQ(m2.value(QLatin1String("id")).toInt(), 2);
    EXPECT_EQ(m2.value(QLatin1String("drive_mode")).toInt(), 1); // direction −1 = inverted
    EXPECT_EQ(m2.value(QLatin1String("homing_offset")).toInt(), 0);
    EXPECT_EQ(m2.value(QLatin1String("range_min")).toInt(), 1200);
    EXPECT_EQ(m2.value(QLatin1String("range_max")).toInt(), 2300);
    EXPECT_EQ(file.value(QLatin1String("index_middle")).toObject().value(QLatin1String("drive_mode")).toInt(), 0);
    // Field order as draccus writes the dataclass.
    const QByteArray text = out.value();
    EXPECT_LT(text.indexOf("\"id\""), text.indexOf("\"drive_mode\""));
    EXPECT_LT(text.indexOf("\"drive_mode\""), text.indexOf("\"homing_offset\""));
    EXPECT_LT(text.indexOf("\"homing_offset\""), text.indexOf("\"range_min\""));
    EXPECT_LT(text.indexOf("\"range_min\""), text.indexOf("\"range_max\""));
}

TEST(LeRobot, DesignRoundTripKeepsEveryMotorField)
{
    const DesignDocument doc = twoMotors();
    Result<QByteArray> out = leRobotCalibration(doc);
    ASSERT_TRUE(out);
    Result<DesignDocument> back = importLeRobotCalibration(doc, out.value());
    ASSERT_TRUE(back) << back.errorString().toStdString();
    EXPECT_EQ(back.value().motors, doc.motors);
    EXPECT_EQ(back.value().design, doc.design);
}

TEST(LeRobot, LeRobotFileRoundTripsByteForByte)
{
    Result<DesignDocument> imported = importLeRobotCalibration(twoMotors(), kLeRobotFile);
    ASSERT_TRUE(imported) << imported.errorString().toStdString();
    // Through the design file too: the offsets and names live in its "lerobot" section.
    Result<DesignDocument> reloaded = parseDesignDocument(serializeDesignDocument(imported.value()));
    ASSERT_TRUE(reloaded) << reloaded.errorString().toStdString();
    Result<QByteArray> again = leRobotCalibration(reloaded.value());
    ASSERT_TRUE(again);
    EXPECT_EQ(again.value().toStdString(), kLeRobotFile.toStdString());
}

TEST(LeRobot, ImportMapsDirectionRangesAndShiftsTheReferenceByTheOffsetChange)
{
    const DesignDocument doc = twoMotors();
    Result<DesignDocument> r = importLeRobotCalibration(doc, kLeRobotFile);
    ASSERT_TRUE(r);
    const MotorCalibration &m1 = r.value().motors[0];
    const MotorCalibration &m2 = r.value().motors[1];
    EXPECT_EQ(m1.direction, 1);
    EXPECT_EQ(m2.direction, -1);
    EXPECT_EQ(m1.minStep, 746);
    EXPECT_EQ(m1.maxStep, 3477);
    // Present = Actual − Offset: offset 0 → −1365 makes the same pose read 1365 steps more.
    EXPECT_EQ(m1.stepRef, 2048 + 1365);
    EXPECT_EQ(m2.stepRef, 2100 - 512);
    EXPECT_DOUBLE_EQ(m1.thetaRef, doc.motors[0].thetaRef);
    EXPECT_DOUBLE_EQ(m2.thetaRef, 1.63);
    // One physical pose: the old reading 2200 is now 2200 + 1365, and θ_A is unchanged.
    EXPECT_DOUBLE_EQ(m1.stepToTheta(2200 + 1365), doc.motors[0].stepToTheta(2200));

    // Homing again with offset 0 brings the reference back.
    QByteArray rehomed = kLeRobotFile;
    rehomed.replace("\"homing_offset\": -1365", "\"homing_offset\": 0");
    Result<DesignDocument> again = importLeRobotCalibration(r.value(), rehomed);
    ASSERT_TRUE(again);
    EXPECT_EQ(again.value().motors[0].stepRef, 2048);
}

TEST(LeRobot, HomingOffsetLimitIsTheSignMagnitudeRegistersRange)
{
    EXPECT_TRUE(encodeSignMagnitude(kLeRobotMaxHomingOffset, kOffsetSignBit).has_value());
    EXPECT_TRUE(encodeSignMagnitude(-kLeRobotMaxHomingOffset, kOffsetSignBit).has_value());
    EXPECT_FALSE(encodeSignMagnitude(kLeRobotMaxHomingOffset + 1, kOffsetSignBit).has_value());
    // −1022 ↔ 0x0BFE, as LeRobot's encode_sign_magnitude(−1022, 11) writes it.
    EXPECT_EQ(encodeSignMagnitude(-1022, kOffsetSignBit).value(), 0x0BFE);
}

TEST(LeRobot, MalformedFilesNameFieldValueAndLimit)
{
    QString e = importError(withField("homing_offset", 2048));
    EXPECT_TRUE(e.contains(QLatin1String("index_middle.homing_offset")) && e.contains(QLatin1String("2048"))
                && e.contains(QLatin1String("2047"))) << e.toStdString();
    e = importError(withField("homing_offset", -3000));
    EXPECT_TRUE(e.contains(QLatin1String("-3000")) && e.contains(QLatin1String("-2047"))) << e.toStdString();
    e = importError(withField("range_min", 4000));
    EXPECT_TRUE(e.contains(QLatin1String("range_min")) && e.contains(QLatin1String("wrap"))) << e.toStdString();
    e = importError(withField("range_max", 4096));
    EXPECT_TRUE(e.contains(QLatin1String("range_max")) && e.contains(QLatin1String("4096"))
                && e.contains(QLatin1String("4095"))) << e.toStdString();
    e = importError(withField("drive_mode", 2));
    EXPECT_TRUE(e.contains(QLatin1String("drive_mode")) && e.contains(QLatin1String("[0, 1]"))) << e.toStdString();
    e = importError(withField("id", 7));
    EXPECT_TRUE(e.contains(QLatin1String("id")) && e.contains(QLatin1String("7")) && e.contains(QLatin1String("1, 2")))
        << e.toStdString();
    e = importError(withField("id", 2));
    EXPECT_TRUE(e.contains(QLatin1String("two motors"))) << e.toStdString();
    e = importError(withField("range_min", 1.5));
    EXPECT_TRUE(e.contains(QLatin1String("range_min")) && e.contains(QLatin1String("1.5"))) << e.toStdString();
    e = importError(withField("range_min", QStringLiteral("746")));
    EXPECT_TRUE(e.contains(QLatin1String("must be an integer")) && e.contains(QLatin1String("\"746\""))) << e.toStdString();
    e = importError(withField("range_max", QJsonValue::Undefined));
    EXPECT_TRUE(e.contains(QLatin1String("index_middle.range_max: missing"))) << e.toStdString();
    e = importError(R"({"index_middle": 3})");
    EXPECT_TRUE(e.contains(QLatin1String("index_middle: must be an object"))) << e.toStdString();
    EXPECT_FALSE(importError("[1, 2]").isEmpty());
    EXPECT_FALSE(importError("{}").isEmpty());
    EXPECT_TRUE(importError("{\"a\": ").contains(QLatin1String("not valid JSON")));
}

TEST(LeRobot, AnOffsetThatCarriesTheReferenceAcrossTheWrapIsRefused)
{
    DesignDocument doc = twoMotors();
    doc.motors[0].stepRef = 100;
    const QString e = importError(withField("homing_offset", 500), doc);
    EXPECT_TRUE(e.contains(QLatin1String("homing_offset")) && e.contains(QLatin1String("-400"))
                && e.contains(QLatin1String("wrap"))) << e.toStdString();
}

TEST(LeRobot, ExtraKeysAreIgnoredAndUnnamedMotorsKept)
{
    QJsonObject file = QJsonDocument::fromJson(kLeRobotFile).object();
    file.remove(QLatin1String("ring_little_thumb"));
    QJsonObject m = file.value(QLatin1String("index_middle")).toObject();
    m.insert(QLatin1String("note"), QStringLiteral("measured"));
    file.insert(QLatin1String("index_middle"), m);
    const DesignDocument doc = twoMotors();
    Result<DesignDocument> r = importLeRobotCalibration(doc, QJsonDocument(file).toJson());
    ASSERT_TRUE(r) << r.errorString().toStdString();
    EXPECT_EQ(r.value().motors[0].minStep, 746);
    EXPECT_EQ(r.value().motors[1], doc.motors[1]);
}

TEST(LeRobot, WithoutAMotorsSectionTheTwoDefaultMotorsAreExported)
{
    Result<QByteArray> out = leRobotCalibration(DesignDocument{});
    ASSERT_TRUE(out);
    const QJsonObject file = QJsonDocument::fromJson(out.value()).object();
    EXPECT_EQ(file.value(QLatin1String("index_middle")).toObject().value(QLatin1String("range_max")).toInt(), 4095);
    EXPECT_EQ(file.value(QLatin1String("ring_little_thumb")).toObject().value(QLatin1String("id")).toInt(), 2);
}

TEST(LeRobot, ANameThatAnUnnamedMotorKeepsIsRefused)
{
    // The file names only motor 2, with the name motor 1 keeps by default: the result would
    // hold two motors called index_middle, which LeRobot's file cannot hold.
    QJsonObject file = QJsonDocument::fromJson(kLeRobotFile).object();
    QJsonObject m = file.value(QLatin1String("ring_little_thumb")).toObject();
    file = QJsonObject{{QStringLiteral("index_middle"), m}};
    QString e = importError(QJsonDocument(file).toJson());
    EXPECT_TRUE(e.contains(QLatin1String("index_middle.id: 2")) && e.contains(QLatin1String("motor 1"))) << e.toStdString();

    // Swapping the two names in one file is fine, and exports again.
    file = QJsonDocument::fromJson(kLeRobotFile).object();
    file = QJsonObject{{QStringLiteral("index_middle"), file.value(QLatin1String("ring_little_thumb"))},
                       {QStringLiteral("ring_little_thumb"), file.value(QLatin1String("index_middle"))}};
    Result<DesignDocument> r = importLeRobotCalibration(twoMotors(), QJsonDocument(file).toJson());
    ASSERT_TRUE(r) << r.errorString().toStdString();
    EXPECT_TRUE(leRobotCalibration(r.value())) << leRobotCalibration(r.value()).errorString().toStdString();
}
