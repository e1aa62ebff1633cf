// SPDX-License-Identifier: GPL-3.0-or-later
// The exported MJCF loaded by MuJoCo itself: a real physics engine cross-checks the kinematics.
#include "dextra/formats/file.h"
#include "dextra/design/sweep.h"
#include "dextra/interop/mjcf.h"
#include "dextra/interop/motors.h"

#include <QDir>
#include <QTemporaryDir>

#include <mujoco/mujoco.h>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

using namespace dextra;
using namespace dextra::interop;

namespace {

struct Loaded
{
    std::unique_ptr<mjModel, void (*)(mjModel *)> model{nullptr, mj_deleteModel};
    std::unique_ptr<mjData, void (*)(mjData *)> data{nullptr, mj_deleteData};
    std::string error;
};

Loaded loadMjcf(const QByteArray &xml)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("model.xml"));
    EXPECT_TRUE(writeFileAtomically(path, xml));
    Loaded l;
    char error[1000] = "";
    l.model.reset(mj_loadXML(path.toLocal8Bit().constData(), nullptr, error, sizeof error));
    l.error = error;
    if (l.model)
        l.data.reset(mj_makeData(l.model.get()));
    return l;
}

DesignDocument tableIII()
{
    Result<DesignDocument> doc = loadDesignDocument(QStringLiteral(DEXTRA_RESOURCES "/designs/table3.json"));
    EXPECT_TRUE(doc) << doc.errorString().toStdString();
    return doc.value();
}

Stroke optimum(const Design &d)
{
    Result<SweepResult> r = sweep(d);
    EXPECT_TRUE(r && r->feasible());
    return r->best;
}

} // namespace

TEST(Mjcf, MuJoCosTendonLengthIsTheCoresLengthOverTheStroke)
{
    const DesignDocument doc = tableIII();
    const Stroke stroke = optimum(doc.design);
    const MjcfOptions options;
    Result<QByteArray> xml = mjcfModel(doc, stroke, provenanceFor(doc, QStringLiteral("table3")), options);
    ASSERT_TRUE(xml) << xml.errorString().toStdString();
    Loaded l = loadMjcf(xml.value());
    ASSERT_TRUE(l.model) << l.error;
    mjModel *m = l.model.get();
    mjData *d = l.data.get();

    // The motor's hinge is joint 0 and the flexion tendon tendon 0, as promised to other tools.
    ASSERT_GE(m->njnt, 2);
    EXPECT_EQ(mj_name2id(m, mjOBJ_JOINT, kMjcfMotorJoint), 0);
    EXPECT_EQ(m->jnt_type[0], mjJNT_HINGE);
    EXPECT_EQ(mj_name2id(m, mjOBJ_TENDON, kMjcfTendon), 0);
    const int slide = mj_name2id(m, mjOBJ_JOINT, kMjcfFingerJoint);
    ASSERT_GE(slide, 0);
    EXPECT_EQ(m->jnt_type[slide], mjJNT_SLIDE);
    EXPECT_DOUBLE_EQ(m->jnt_stiffness[slide], options.fingerStiffness);
    const int servo = mj_name2id(m, mjOBJ_ACTUATOR, kMjcfActuator);
    ASSERT_GE(servo, 0);
    EXPECT_EQ(m->actuator_ctrllimited[servo], 1);
    const auto [lo, hi] = softLimitAngles(handMotors(doc).front());
    EXPECT_NEAR(m->actuator_ctrlrange[2 * servo], lo, 1e-12);
    EXPECT_NEAR(m->actuator_ctrlrange[2 * servo + 1], hi, 1e-12);
    EXPECT_NEAR(m->jnt_range[0], lo, 1e-12);
    EXPECT_NEAR(m->jnt_range[1], hi, 1e-12);

    // Sweep the motor over the stroke (and a little beyond): MuJoCo's length vs ℓ(θ_A).
    double worst = 0;
    const int samples = 200;
    const double from = stroke.thetaA0 - 0.1;
    const double to = stroke.thetaA0 + stroke.deltaThetaA + 0.1;
    for (int i = 0; i <= samples; ++i) {
        const double theta = from + (to - from) * i / samples;
        mj_resetData(m, d);
        d->qpos[m->jnt_qposadr[0]] = theta;
        mj_forward(m, d);
        const Pose pose = evaluatePose(doc.design.geometry, theta);
        ASSERT_TRUE(pose.valid);
        const double mujoco = d->ten_length[0] - options.fingerRun;
        worst = std::max(worst, std::abs(mujoco - pose.length));
        // The tendon wraps the pulley (site, two tangent points, site) whenever the core's does.
        if (pose.wrap > 1e-6) {
            EXPECT_EQ(d->ten_wrapnum[0], 4) << "theta " << theta;
        }
    }
    std::printf("[ mujoco   ] %s: max |tendon length - core l(theta_A)| = %.3g m over %d poses\n",
                mj_versionString(), worst, samples + 1);
    EXPECT_LT(worst, 1e-9);

    // The finger's pull is the core's pull: the slider takes up ℓ(θ_A) − ℓ(θ_A0).
    mj_resetData(m, d);
    const double end = stroke.thetaA0 + stroke.deltaThetaA;
    d->qpos[m->jnt_qposadr[0]] = end;
    d->qpos[m->jnt_qposadr[slide]] = stroke.pullLength;
    mj_forward(m, d);
    EXPECT_NEAR(d->ten_length[0], m->tendon_range[1], 1e-9);
}

TEST(Mjcf, TheServoFlexesTheFingerInSimulation)
{
    const DesignDocument doc = tableIII();
    const Stroke stroke = optimum(doc.design);
    Result<QByteArray> xml = mjcfModel(doc, stroke, provenanceFor(doc, QStringLiteral("table3")));
    ASSERT_TRUE(xml);
    Loaded l = loadMjcf(xml.value());
    ASSERT_TRUE(l.model) << l.error;
    mjModel *m = l.model.get();
    mjData *d = l.data.get();
    const int slide = mj_name2id(m, mjOBJ_JOINT, kMjcfFingerJoint);
    d->qpos[m->jnt_qposadr[0]] = stroke.thetaA0;
    d->ctrl[0] = stroke.thetaA0 + stroke.deltaThetaA;
    for (int i = 0; i < 3000; ++i)
        mj_step(m, d);
    // The taut tendon carries the lever's motion to the finger; the spring keeps it taut.
    const double theta = d->qpos[m->jnt_qposadr[0]];
    const Pose now = evaluatePose(doc.design.geometry, theta);
    const Pose start = evaluatePose(doc.design.geometry, stroke.thetaA0);
    EXPECT_GT(theta, stroke.thetaA0 + 0.5 * stroke.deltaThetaA);
    std::printf("[ mujoco   ] after 3 s: theta_A %.5f, finger pulled %.6f m, core pull %.6f m\n", theta,
                d->qpos[m->jnt_qposadr[slide]], now.length - start.length);
    EXPECT_NEAR(d->qpos[m->jnt_qposadr[slide]], now.length - start.length, 5e-4);
}

TEST(Mjcf, SoftLimitsThatCutTheStrokeAreRefused)
{
    DesignDocument doc = tableIII();
    const Stroke stroke = optimum(doc.design);
    doc.motors[0].maxStep = doc.motors[0].thetaToStep(stroke.thetaA0 + 0.5 * stroke.deltaThetaA);
    Result<QByteArray> xml = mjcfModel(doc, stroke, provenanceFor(doc, QStringLiteral("table3")));
    ASSERT_FALSE(xml);
    EXPECT_TRUE(xml.errorString().contains(QLatin1String("soft limits"))) << xml.errorString().toStdString();
}

TEST(Mjcf, CarriesItsProvenance)
{
    const DesignDocument doc = tableIII();
    const Provenance p = provenanceFor(doc, QStringLiteral("my-hand v2"));
    Result<QByteArray> xml = mjcfModel(doc, optimum(doc.design), p);
    ASSERT_TRUE(xml);
    EXPECT_EQ(findProvenance(xml.value()), p);
}
