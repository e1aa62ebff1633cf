// SPDX-License-Identifier: GPL-3.0-or-later
// The calibration round trip on the simulated hand: midpoint calibration, record extension and
// flexion by jogging, build the calibration, save it in the design file, load it, apply the
// design, and check that the commanded lever angles are the ones the simulator's arm takes.
#include "dextra/sim/simtransport.h"
#include "dextra/design/designfile.h"
#include "dextra/bus/buscontroller.h"
#include "dextra/bus/calibration.h"
#include "dextra/design/operatingpoint.h"
#include "dextra/bus/stsprotocol.h"
#include "dextra/design/stroke.h"

#include <gtest/gtest.h>

#include <numbers>

using namespace dextra;
using namespace dextra::sts;

namespace {

int present(BusController &bus, int id)
{
    return wordAt(bus.read(id, RegPresentPosition, 2).value(), 0);
}

void jogTo(BusController &bus, SimTransport &sim, int id, int step)
{
    ASSERT_TRUE(bus.setGoal(id, step));
    sim.waitUntil(sim.now() + 0.3);
}

} // namespace

TEST(Calibration, RoundTripThroughTheDesignFile)
{
    SimTransport sim;
    ASSERT_TRUE(sim.open());
    BusController bus(sim);
    const Design design;
    std::vector<Stroke> strokes;

    DesignDocument doc;
    doc.design = design;
    for (int m = 0; m < 2; ++m) {
        const int id = m + 1;
        sim::SimServo &servo = sim.simulator()->servo(m);
        // 1. Midpoint: the arm held at extension reads 2048 from now on.
        ASSERT_TRUE(bus.calibrateMidpoint(id));
        EXPECT_EQ(present(bus, id), 2048);
        const double thetaAtExtension = servo.theta(); // the reference pose (known angle)
        strokes.push_back(evaluateStroke(design, thetaAtExtension)); // the design starts there
        ASSERT_TRUE(strokes.back().feasible);
        // 2. Record extension and flexion by jogging (motor 2 is mirrored: steps go down).
        ASSERT_TRUE(bus.setTorque(id, true));
        const int ext = present(bus, id);
        const int towardsFlexion = m == 0 ? 1 : -1;
        jogTo(bus, sim, id, ext + towardsFlexion * 250); // it stalls with the finger on the palm
        const int flex = present(bus, id);
        jogTo(bus, sim, id, ext);
        // 3. Build the calibration.
        auto c = calibrationFromRecord({id, ext, flex, thetaAtExtension, 20});
        ASSERT_TRUE(c) << c.errorString().toStdString();
        EXPECT_EQ(c->direction, m == 0 ? 1 : -1);
        doc.motors.push_back(*c);
    }
    // 4. Save and load.
    auto loaded = parseDesignDocument(serializeDesignDocument(doc));
    ASSERT_TRUE(loaded) << loaded.errorString().toStdString();
    EXPECT_EQ(loaded->motors, doc.motors);
    bus.setCalibrations(loaded->motors);

    // 5. Apply the design (no over-flex): the measured angles follow the calibration within
    //    a step, and a goal past the recorded travel is refused.
    for (int m = 0; m < 2; ++m) {
        const MotorCalibration &c = loaded->motors[std::size_t(m)];
        const Stroke &stroke = strokes[std::size_t(m)];
        auto goals = motorPoses(c, stroke, 0.0);
        ASSERT_TRUE(goals) << goals.errorString().toStdString();
        EXPECT_EQ(goals->extension, c.stepRef);
        jogTo(bus, sim, c.id, goals->flexion);
        const double measured = c.stepToTheta(present(bus, c.id));
        EXPECT_NEAR(measured, sim.simulator()->servo(m).theta(), kRadPerStep * 1.01);
        EXPECT_NEAR(measured, stroke.thetaA0 + stroke.deltaThetaA, 2 * kRadPerStep);
        const auto tooFar = motorPoses(c, stroke, 0.3);
        ASSERT_FALSE(tooFar);
        EXPECT_TRUE(tooFar.errorString().contains(QStringLiteral("soft limits")));
    }
}

TEST(Calibration, RefusesTooShortTravelsAndTheEncoderWrap)
{
    EXPECT_FALSE(calibrationFromRecord({1, 2000, 2005, 1.7, 20}));
    const auto wrap = calibrationFromRecord({1, 4000, 4090, 1.7, 20});
    ASSERT_FALSE(wrap);
    EXPECT_TRUE(wrap.errorString().contains(QStringLiteral("0/4095 wrap")));
    const auto ok = calibrationFromRecord({2, 1932, 1672, 1.75, 20});
    ASSERT_TRUE(ok);
    EXPECT_EQ(ok->direction, -1);
    EXPECT_EQ(ok->minStep, 1652);
    EXPECT_EQ(ok->maxStep, 1952);
    EXPECT_NEAR(ok->stepToTheta(1672), 1.75 + 260 * kRadPerStep, 1e-12);
}
