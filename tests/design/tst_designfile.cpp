// SPDX-License-Identifier: GPL-3.0-or-later
// The parameter-set file: every malformed case rejected with the field named, exact round trip,
// atomic save.
#include "dextra/design/designfile.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace dextra;

namespace {

const char *kMinimal = R"({"format": "dextra-design", "version": 1, "R_A": 0.1126, "R_B": 0.008,
 "H": 0.1233, "L": 0.0069, "target_pull": 0.03131, "theta_min": 1.5708, "theta_max": 2.6, "gamma": 0.01})";

/// The minimal file with one key replaced (or removed when `value` is empty).
QByteArray withKey(const char *key, const char *value)
{
    QJsonObject o = QJsonDocument::fromJson(kMinimal).object();
    if (*value)
        o.insert(QLatin1String(key), QJsonDocument::fromJson(QByteArray("[") + value + "]").array().at(0));
    else
        o.remove(QLatin1String(key));
    return QJsonDocument(o).toJson();
}

} // namespace

TEST(DesignFile, MinimalFileFromTheIssueLoads)
{
    auto doc = parseDesignDocument(kMinimal);
    ASSERT_TRUE(doc.ok()) << doc.errorString().toStdString();
    EXPECT_DOUBLE_EQ(doc->design.geometry.rA, 0.1126);
    EXPECT_DOUBLE_EQ(doc->design.thetaMin, 1.5708);
    EXPECT_EQ(doc->design.candidates, Design{}.candidates); // optional keys default
    EXPECT_TRUE(doc->motors.empty());
}

TEST(DesignFile, FileWithoutServoOrLoadGetsTheDocumentedDefaults)
{
    // Files written before the load model have neither key: the built hand's ST3025 at 12 V pulling
    // the paper's one finger with μ = 0.15.
    auto doc = parseDesignDocument(kMinimal);
    ASSERT_TRUE(doc.ok()) << doc.errorString().toStdString();
    EXPECT_EQ(doc->design.servoModel, QStringLiteral("ST3025"));
    EXPECT_EQ(doc->design.supplyVoltage, 12.0);
    EXPECT_EQ(doc->design.load, FingerLoad::singleFinger());
    EXPECT_EQ(doc->design.load.friction, 0.15);
    // A partial object keeps the defaults of what it leaves out.
    auto partial = parseDesignDocument(withKey("load", "{\"friction\": 0.3}"));
    ASSERT_TRUE(partial.ok()) << partial.errorString().toStdString();
    EXPECT_EQ(partial->design.load.friction, 0.3);
    EXPECT_EQ(partial->design.load.fingers, FingerLoad::singleFinger().fingers);
    auto none = parseDesignDocument(withKey("load", "{\"fingers\": []}"));
    ASSERT_TRUE(none.ok()) << none.errorString().toStdString();
    EXPECT_TRUE(none->design.load.fingers.empty());
}

TEST(DesignFile, ShippedTableIIIDesignLoads)
{
    auto doc = loadDesignDocument(QStringLiteral(DEXTRA_RESOURCES "/designs/table3.json"));
    ASSERT_TRUE(doc.ok()) << doc.errorString().toStdString();
    EXPECT_EQ(doc->design.geometry, Geometry{});
    ASSERT_EQ(doc->motors.size(), 2u);
    EXPECT_EQ(doc->motors[1].direction, -1);
}

struct MalformedCase
{
    const char *name;
    QByteArray json;
    const char *expected; ///< must appear in the message
};

class DesignFileMalformed : public ::testing::TestWithParam<MalformedCase>
{};

TEST_P(DesignFileMalformed, IsRejectedNamingTheProblem)
{
    const MalformedCase &c = GetParam();
    auto doc = parseDesignDocument(c.json);
    ASSERT_FALSE(doc.ok()) << c.name;
    EXPECT_TRUE(doc.errorString().contains(QLatin1String(c.expected)))
        << c.name << ": " << doc.errorString().toStdString();
}

INSTANTIATE_TEST_SUITE_P(
    AllCases, DesignFileMalformed,
    ::testing::Values(
        MalformedCase{"empty", "", "not valid JSON"},
        MalformedCase{"truncated", QByteArray(kMinimal).left(40), "not valid JSON at line 1"},
        MalformedCase{"array", "[1, 2]", "one JSON object"},
        MalformedCase{"no format", withKey("format", ""), "format: missing"},
        MalformedCase{"wrong format", withKey("format", "\"tiled-map\""), "format: expected \"dextra-design\""},
        MalformedCase{"future version", withKey("version", "2"), "version: 2 is newer"},
        MalformedCase{"fractional version", withKey("version", "1.5"), "version: must be an integer"},
        MalformedCase{"missing R_A", withKey("R_A", ""), "R_A: missing"},
        MalformedCase{"string R_B", withKey("R_B", "\"8 mm\""), "R_B: must be a number, got a string"},
        MalformedCase{"null H", withKey("H", "null"), "H: must be a number, got null"},
        MalformedCase{"negative R_A", withKey("R_A", "-0.1"), "R_A: must be > 0"},
        MalformedCase{"zero R_B", withKey("R_B", "0"), "R_B: must be > 0"},
        MalformedCase{"huge L", withKey("L", "1e6"), "L: must be within"},
        MalformedCase{"overflow", withKey("target_pull", "1e999"), "target_pull"},
        MalformedCase{"zero pull", withKey("target_pull", "0"), "target_pull: must be > 0"},
        MalformedCase{"empty range", withKey("theta_max", "1.0"), "empty start-angle range"},
        MalformedCase{"negative gamma", withKey("gamma", "-1"), "gamma"},
        MalformedCase{"zero candidates", withKey("candidates", "0"), "candidates: must be an integer in"},
        MalformedCase{"bad solver", withKey("solver", "\"magic\""), "solver: expected \"exact\" or \"paper\""},
        MalformedCase{"zero step", withKey("step", "0"), "step"},
        MalformedCase{"motors not array", withKey("motors", "{}"), "motors: must be an array"},
        MalformedCase{"motor not object", withKey("motors", "[3]"), "motors[0]: must be an object"},
        MalformedCase{"motor without id", withKey("motors", "[{\"direction\": 1}]"), "motors[0].id: missing"},
        MalformedCase{"motor bad direction", withKey("motors", "[{\"id\": 1, \"direction\": 0}]"), "direction must be 1 or -1"},
        MalformedCase{"motor step range", withKey("motors", "[{\"id\": 1, \"max_step\": 5000}]"), "motors[0].max_step"},
        MalformedCase{"motor limits crossed", withKey("motors", "[{\"id\": 1, \"min_step\": 3000, \"max_step\": 1000}]"),
                      "soft limits"},
        MalformedCase{"duplicate ids", withKey("motors", "[{\"id\": 1}, {\"id\": 1}]"), "motors[1].id: 1 is used twice"},
        MalformedCase{"notes not string", withKey("notes", "7"), "notes: must be a string"},
        MalformedCase{"tip in pulley", withKey("R_B", "0.3"), "inside the pulley"},
        MalformedCase{"servo not object", withKey("servo", "\"ST3025\""), "servo: must be an object"},
        MalformedCase{"unknown servo", withKey("servo", "{\"model\": \"MG996\"}"), "servo.model: servo model must be one of ST3025"},
        MalformedCase{"servo voltage low", withKey("servo", "{\"model\": \"ST3025\", \"voltage_v\": 5}"),
                      "servo.voltage_v: servo ST3025: voltage must be in [9, 12.6] V, got 5"},
        MalformedCase{"servo voltage string", withKey("servo", "{\"voltage_v\": \"12V\"}"), "servo.voltage_v: must be a number"},
        MalformedCase{"load not object", withKey("load", "[]"), "load: must be an object"},
        MalformedCase{"negative friction", withKey("load", "{\"friction\": -0.1}"), "load.friction must be in [0, 2], got -0.1"},
        MalformedCase{"fingers not array", withKey("load", "{\"fingers\": 2}"), "load.fingers: must be an array"},
        MalformedCase{"finger without preload", withKey("load", "{\"fingers\": [{\"stiffness_n_per_m\": 200}]}"),
                      "load.fingers[0].preload_n: missing"},
        MalformedCase{"negative stiffness", withKey("load", "{\"fingers\": [{\"preload_n\": 4, \"stiffness_n_per_m\": -200}]}"),
                      "load.fingers[0].stiffness_n_per_m must be in [0, 1e+06], got -200"},
        MalformedCase{"negative mass", withKey("load", "{\"fingers\": [{\"preload_n\": 4, \"stiffness_n_per_m\": 200, \"mass_kg\": -1}]}"),
                      "load.fingers[0].mass_kg"}),
    [](const ::testing::TestParamInfo<MalformedCase> &param) {
        std::string n = param.param.name;
        for (char &ch : n)
            if (!std::isalnum(static_cast<unsigned char>(ch)))
                ch = '_';
        return n;
    });

TEST(DesignFile, RoundTripIsExact)
{
    DesignDocument doc;
    doc.design.geometry = {0.1126000000000001, 0.0080000000000003, 0.1233, -0.0069};
    doc.design.thetaMin = 1.5707963267948966;
    doc.design.thetaMax = 2.6;
    doc.design.targetPull = 0.031310000000000004;
    doc.design.gamma = 1e-7;
    doc.design.candidates = 777;
    doc.design.solver = Solver::Paper;
    doc.design.step = 0.0013;
    doc.design.maxStroke = 1.25;
    doc.design.minClearance = 0.0015;
    doc.motors = {MotorCalibration::defaultFor(0), MotorCalibration::defaultFor(1)};
    doc.motors[1].thetaRef = 1.7472;
    doc.motors[1].minStep = 100;
    doc.design.servoModel = QStringLiteral("STS3215-12V");
    doc.design.supplyVoltage = 11.1;
    doc.design.load = FingerLoad::builtHandMotor(1);
    doc.design.load.friction = 0.21;
    doc.notes = QStringLiteral("Zürich build 3 — 手");
    doc.extra.insert(QStringLiteral("calibration_log"), QJsonArray{1, 2, 3});

    auto back = parseDesignDocument(serializeDesignDocument(doc));
    ASSERT_TRUE(back.ok()) << back.errorString().toStdString();
    EXPECT_EQ(back.value(), doc);
    // And the bytes are stable: save(load(save(x))) == save(x).
    EXPECT_EQ(serializeDesignDocument(back.value()), serializeDesignDocument(doc));
}

TEST(DesignFile, SaveIsAtomicAndLoadNamesThePath)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("hand.json"));
    DesignDocument doc;
    ASSERT_TRUE(saveDesignDocument(doc, path).ok());
    auto loaded = loadDesignDocument(path);
    ASSERT_TRUE(loaded.ok());
    EXPECT_EQ(loaded->design, doc.design);

    // Saving into a folder that does not exist fails cleanly and leaves nothing behind.
    const Status bad = saveDesignDocument(doc, dir.filePath(QStringLiteral("missing/hand.json")));
    EXPECT_FALSE(bad.ok());
    EXPECT_TRUE(bad.errorString().contains(QStringLiteral("missing/hand.json")));

    // A file that cannot be written keeps its old content (QSaveFile never truncates first).
    QFile::setPermissions(dir.path(), QFile::ReadOwner | QFile::ExeOwner);
    doc.design.geometry.rA = 0.05;
    const Status denied = saveDesignDocument(doc, path);
    QFile::setPermissions(dir.path(), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
    if (!denied.ok()) { // root may write anyway; then there is nothing to check
        auto again = loadDesignDocument(path);
        ASSERT_TRUE(again.ok());
        EXPECT_DOUBLE_EQ(again->design.geometry.rA, 0.1126);
    }

    auto missing = loadDesignDocument(dir.filePath(QStringLiteral("nope.json")));
    ASSERT_FALSE(missing.ok());
    EXPECT_TRUE(missing.errorString().contains(QStringLiteral("nope.json")));
}
