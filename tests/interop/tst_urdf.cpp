// SPDX-License-Identifier: GPL-3.0-or-later
// The URDF checked by urdfdom's check_urdf, the ros2_control fragment read back as XML.
#include "dextra/formats/file.h"
#include "dextra/interop/lerobot.h"
#include "dextra/interop/motors.h"
#include "dextra/interop/urdf.h"

#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QXmlStreamReader>

#include <gtest/gtest.h>

#include <map>

using namespace dextra;
using namespace dextra::interop;

namespace {

DesignDocument tableIII()
{
    Result<DesignDocument> doc = loadDesignDocument(QStringLiteral(DEXTRA_RESOURCES "/designs/table3.json"));
    EXPECT_TRUE(doc) << doc.errorString().toStdString();
    return doc.value();
}

struct CheckUrdf
{
    int exitCode = -1;
    QString output;
};

CheckUrdf checkUrdf(const QByteArray &urdf)
{
    const QString tool = QStandardPaths::findExecutable(QStringLiteral("check_urdf"));
    EXPECT_FALSE(tool.isEmpty()) << "check_urdf not found: install liburdfdom-tools";
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("hand.urdf"));
    EXPECT_TRUE(writeFileAtomically(path, urdf));
    QProcess p;
    p.start(tool, {path});
    EXPECT_TRUE(p.waitForFinished(30000));
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
            QString::fromUtf8(p.readAllStandardOutput() + p.readAllStandardError())};
}

/// Every `<param name=…>` of every `<joint>` in the fragment, by joint name.
std::map<QString, std::map<QString, QString>> jointParams(const QByteArray &xml)
{
    std::map<QString, std::map<QString, QString>> joints;
    QXmlStreamReader r(xml);
    QString joint;
    QString prefix;
    while (!r.atEnd()) {
        r.readNext();
        if (r.isStartElement() && r.name() == QLatin1String("joint"))
            joint = r.attributes().value(QLatin1String("name")).toString();
        else if (r.isEndElement() && r.name() == QLatin1String("joint"))
            joint.clear();
        else if (r.isStartElement() && r.name() == QLatin1String("command_interface"))
            prefix = QStringLiteral("command.");
        else if (r.isEndElement() && r.name() == QLatin1String("command_interface"))
            prefix.clear();
        else if (r.isStartElement() && r.name() == QLatin1String("param") && !joint.isEmpty()) {
            const QString name = r.attributes().value(QLatin1String("name")).toString();
            joints[joint][prefix + name] = r.readElementText();
        }
    }
    EXPECT_FALSE(r.hasError()) << r.errorString().toStdString();
    return joints;
}

} // namespace

TEST(Urdf, CheckUrdfAcceptsTheTwoActuators)
{
    const DesignDocument doc = tableIII();
    Result<QByteArray> urdf = urdfModel(doc, provenanceFor(doc, QStringLiteral("table3")));
    ASSERT_TRUE(urdf) << urdf.errorString().toStdString();
    const CheckUrdf r = checkUrdf(urdf.value());
    EXPECT_EQ(r.exitCode, 0) << r.output.toStdString();
    EXPECT_TRUE(r.output.contains(QLatin1String("Successfully Parsed XML"))) << r.output.toStdString();
    EXPECT_TRUE(r.output.contains(QLatin1String("root Link: base_link"))) << r.output.toStdString();
    EXPECT_TRUE(r.output.contains(QLatin1String("motor1_lever")) && r.output.contains(QLatin1String("motor2_lever")))
        << r.output.toStdString();
}

TEST(Urdf, CheckUrdfCanFail)
{
    // The same file with a limit removed: proves the test above could fail.
    const DesignDocument doc = tableIII();
    QByteArray urdf = urdfModel(doc, provenanceFor(doc, QStringLiteral("table3"))).value();
    const int at = urdf.indexOf("<limit ");
    ASSERT_GE(at, 0);
    urdf.remove(at, urdf.indexOf("/>", at) + 2 - at);
    EXPECT_NE(checkUrdf(urdf).exitCode, 0);
}

TEST(Urdf, JointLimitsAreTheSoftLimitsInThetaA)
{
    const DesignDocument doc = tableIII();
    const QByteArray urdf = urdfModel(doc, provenanceFor(doc, QStringLiteral("table3"))).value();
    QXmlStreamReader r(urdf);
    std::vector<std::pair<double, double>> limits;
    while (!r.atEnd())
        if (r.readNext() == QXmlStreamReader::StartElement && r.name() == QLatin1String("limit"))
            limits.emplace_back(r.attributes().value(QLatin1String("lower")).toDouble(),
                                r.attributes().value(QLatin1String("upper")).toDouble());
    ASSERT_EQ(limits.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        const MotorCalibration &c = doc.motors[i];
        // Motor 2 is mirrored (direction −1): its max_step is its smallest θ_A.
        const double a = c.stepToTheta(c.minStep), b = c.stepToTheta(c.maxStep);
        EXPECT_DOUBLE_EQ(limits[i].first, std::min(a, b));
        EXPECT_DOUBLE_EQ(limits[i].second, std::max(a, b));
    }
}

TEST(Ros2Control, WaveshareParametersGiveTheDesignsThetaForEveryTick)
{
    DesignDocument doc = tableIII();
    doc.motors[1].stepRef = 2300;
    doc.motors[1].thetaRef = 1.7;
    Result<QByteArray> fragment = ros2ControlFragment(doc, provenanceFor(doc, QStringLiteral("table3")));
    ASSERT_TRUE(fragment) << fragment.errorString().toStdString();
    const auto joints = jointParams(fragment.value());
    ASSERT_EQ(joints.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        const MotorCalibration &c = doc.motors[i];
        const auto &p = joints.at(QStringLiteral("${prefix}motor%1_joint").arg(i + 1));
        EXPECT_EQ(p.at(QStringLiteral("id")).toInt(), c.id);
        EXPECT_EQ(p.at(QStringLiteral("inverted")), c.direction == -1 ? QStringLiteral("true") : QStringLiteral("false"));
        // The driver's conversion, applied to the written numbers, is the design's mapping.
        WaveshareJoint j;
        j.offset = p.at(QStringLiteral("offset")).toDouble();
        j.inverted = p.at(QStringLiteral("inverted")) == QLatin1String("true");
        for (int tick : {0, c.minStep, c.stepRef, c.maxStep, 4095})
            EXPECT_NEAR(j.jointAngle(tick), c.stepToTheta(tick), 1e-12) << "motor " << i + 1 << " tick " << tick;
        const auto [lo, hi] = softLimitAngles(c);
        EXPECT_DOUBLE_EQ(p.at(QStringLiteral("command.min")).toDouble(), lo);
        EXPECT_DOUBLE_EQ(p.at(QStringLiteral("command.max")).toDouble(), hi);
    }
    EXPECT_TRUE(fragment.value().contains("<plugin>waveshare_servos/WaveshareServos</plugin>"));
    EXPECT_TRUE(fragment.value().contains("xacro:macro name=\"dextra_hand_ros2_control\""));
}

TEST(Ros2Control, RegisterCommentCarriesTheLeRobotHomingOffset)
{
    const DesignDocument doc = tableIII();
    const QByteArray file = R"({"index_middle": {"id": 1, "drive_mode": 0, "homing_offset": -300, "range_min": 1500, "range_max": 2600}})";
    Result<DesignDocument> homed = importLeRobotCalibration(doc, file);
    ASSERT_TRUE(homed);
    const QByteArray fragment = ros2ControlFragment(homed.value(), provenanceFor(doc, QStringLiteral("t"))).value();
    EXPECT_TRUE(fragment.contains("id 1, homing_offset (reg 31) -300, range_min 1500, range_max 2600")) << fragment.toStdString();
}
