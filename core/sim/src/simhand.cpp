// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/sim/simhand.h"

#include "dextra/bus/controltable.h"
#include "dextra/bus/stsprotocol.h"
#include "dextra/design/loadprediction.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace dextra::sim {

using namespace dextra::sts;

namespace {

constexpr int kFirstRamAddress = 40;

bool writableAddress(int a)
{
    // 0–4 are version/model (read-only), 56… are feedback (read-only).
    return a >= 5 && a <= 55;
}

double stepsToRad() { return kRadPerStep; }

} // namespace

ServoSpec builtHandServo()
{
    return servoSpec(QStringLiteral("ST3025"), 12.0).value();
}

HandConfig HandConfig::builtHand()
{
    HandConfig c;
    for (int i = 0; i < 2; ++i) {
        MotorSetup &m = c.motors[std::size_t(i)];
        m.physical = MotorCalibration::defaultFor(i);
        m.id = m.physical.id;
        m.initialStep = firmwarePositions(i).extension;
    }
    return c;
}

// ---- SimServo -----------------------------------------------------------------------------

SimServo::SimServo(int id, const MotorCalibration &physical, int initialStep, const ServoParams &params)
    : m_params(params)
    , m_physical(physical)
    , m_raw(initialStep)
    , m_temperature(params.ambientTemperature)
{
    for (const Register &r : controlTable()) {
        if (r.address >= kEepromEnd)
            continue;
        const std::uint16_t raw = r.encode(r.defaultValue).value_or(0);
        m_persisted[r.address] = std::uint8_t(raw & 0xFF);
        if (r.size == 2)
            m_persisted[std::size_t(r.address + 1)] = std::uint8_t(raw >> 8);
    }
    m_persisted[RegId] = std::uint8_t(id);
    resetRam();
}

void SimServo::resetRam()
{
    m_ram.fill(0);
    std::copy(m_persisted.begin(), m_persisted.end(), m_ram.begin());
    m_ram[RegLock] = 1;                 // ST3025: lock reads 1 after power-up
    m_ram[RegTorqueLimit] = m_ram[RegMaxTorque];
    m_ram[RegTorqueLimit + 1] = m_ram[RegMaxTorque + 1];
    m_pending.clear();
    m_regWrite.reset();
    m_goalActive = false;
    m_activeGoal = 0;
    m_omega = 0;
    m_outputLimit = m_params.spec.stallTorque;
    m_overloadFor = m_overcurrentFor = 0;
    m_overloadTripped = m_overcurrentTripped = false;
    refreshFeedback(0, 0);
    protect(0);
}

void SimServo::powerCycle()
{
    resetRam();
}

int SimServo::regWord(int address) const
{
    return m_ram[std::size_t(address)] | (m_ram[std::size_t(address + 1)] << 8);
}

void SimServo::setWord(int address, std::uint16_t v)
{
    m_ram[std::size_t(address)] = std::uint8_t(v & 0xFF);
    m_ram[std::size_t(address + 1)] = std::uint8_t(v >> 8);
}

int SimServo::offset() const
{
    return decodeSignMagnitude(std::uint16_t(regWord(RegOffset)), kOffsetSignBit);
}

int SimServo::clampGoal(int goal) const
{
    const int lo = regWord(RegMinAngle);
    const int hi = regWord(RegMaxAngle);
    if (lo == 0 && hi == 0)
        return goal; // multi-turn: no limits
    return std::clamp(goal, lo, std::max(lo, hi));
}

double SimServo::write(int address, const QByteArray &data, double t)
{
    bool touched[87] = {};
    for (int i = 0; i < data.size(); ++i) {
        const int a = address + i;
        if (a >= int(m_ram.size()))
            break;
        if (!writableAddress(a))
            continue;
        m_ram[std::size_t(a)] = std::uint8_t(data[i]);
        touched[a] = true;
    }
    bool eepromTouched = false;
    for (int a = 0; a < kEepromEnd; ++a)
        eepromTouched = eepromTouched || touched[a];

    if (touched[RegMode])
        m_ram[RegTorqueEnable] = 0; // ST3025: a mode write clears torque
    if (touched[RegTorqueEnable]) {
        const int v = m_ram[RegTorqueEnable];
        if (v == kTorqueCalibrate) {
            // Midpoint calibration: present position becomes 2048; reg 40 then reads 0.
            const int present = regWord(RegPresentPosition);
            int newOffset = offset() + (present - kCentreStep);
            newOffset = ((newOffset + 2047) % 4096 + 4096) % 4096 - 2047; // keep |offset| ≤ 2047
            setWord(RegOffset, encodeSignMagnitude(newOffset, kOffsetSignBit).value_or(0));
            touched[RegOffset] = true;
            eepromTouched = true;
            m_ram[RegTorqueEnable] = 0;
            refreshFeedback(0, 0);
        } else if (v == 1 && m_ram[RegMode] == ModeStep) {
            m_pending.push_back({t + m_params.spec.latency, int(std::lround(m_raw)) - offset()}); // holds: moves are relative
        } else if (v == 1) {
            m_pending.push_back({t + m_params.spec.latency,
                                 clampGoal(decodeSignMagnitude(std::uint16_t(regWord(RegGoalPosition)),
                                                               kPositionSignBit))});
        } else {
            m_ram[RegTorqueEnable] = 0;
            m_pending.clear();
            m_goalActive = false;
        }
    }
    if (touched[RegGoalPosition] || touched[RegGoalPosition + 1]) {
        const int goal = decodeSignMagnitude(std::uint16_t(regWord(RegGoalPosition)), kPositionSignBit);
        if (torqueOn() && m_ram[RegMode] == ModeStep) // a relative move from where the shaft is, no angle limits
            m_pending.push_back({t + m_params.spec.latency, int(std::lround(m_raw)) - offset() + goal});
        else if (torqueOn())
            m_pending.push_back({t + m_params.spec.latency, clampGoal(goal)});
        m_lastGoalTime = t;
    }
    double delay = 0;
    if (eepromTouched && m_ram[RegLock] == 0) {
        for (int a = 0; a < kEepromEnd; ++a)
            if (touched[a])
                m_persisted[std::size_t(a)] = m_ram[std::size_t(a)];
        delay = m_params.eepromAckDelay;
    }
    return delay;
}

QByteArray SimServo::read(int address, int length) const
{
    QByteArray out;
    for (int i = 0; i < length; ++i) {
        const int a = address + i;
        out.append(a < int(m_ram.size()) ? char(m_ram[std::size_t(a)]) : char(0));
    }
    return out;
}

void SimServo::regWrite(int address, const QByteArray &data)
{
    m_regWrite = std::make_pair(address, data);
    m_ram[RegAsyncFlag] = 1;
}

bool SimServo::action(double t)
{
    if (!m_regWrite)
        return false;
    const auto [address, data] = *m_regWrite;
    m_regWrite.reset();
    m_ram[RegAsyncFlag] = 0;
    write(address, data, t);
    return true;
}

void SimServo::recovery()
{
    // Registers 6–39 to factory values, ID kept, persisted even with the lock closed.
    for (const Register &r : controlTable()) {
        if (r.address < RegBaudRate || r.address >= kEepromEnd)
            continue;
        const std::uint16_t raw = r.encode(r.defaultValue).value_or(0);
        m_ram[r.address] = std::uint8_t(raw & 0xFF);
        if (r.size == 2)
            m_ram[std::size_t(r.address + 1)] = std::uint8_t(raw >> 8);
    }
    for (int a = RegBaudRate; a < kEepromEnd; ++a)
        m_persisted[std::size_t(a)] = m_ram[std::size_t(a)];
}

double SimServo::goalTheta() const
{
    return m_physical.stepToTheta(m_activeGoal + offset());
}

void SimServo::step(double t, double dt, double torqueTheta, double loadInertia)
{
    while (!m_pending.empty() && m_pending.front().time <= t) {
        m_activeGoal = m_pending.front().goal;
        m_goalActive = true;
        m_pending.pop_front();
    }
    // What the motor may deliver: the torque limit (48), or the protective torque (34) once
    // the overload or over-current protection has tripped.
    int limit = std::clamp(regWord(RegTorqueLimit), 0, 1000);
    if (protectionActive())
        limit = std::min(limit, m_ram[RegProtectiveTorque] * 10);
    const double torqueShare = limit / 1000.0;
    m_outputLimit = m_params.spec.stallTorque * torqueShare;
    // External torque expressed along increasing raw steps.
    const double torqueRaw = torqueTheta * m_physical.direction;
    const int mode = m_ram[RegMode];
    const bool speedControlled = mode == ModeWheel || mode == ModePwm; // no position target at all
    if (!torqueOn() || (!speedControlled && !m_goalActive)) {
        m_omega = 0;
        refreshFeedback(torqueOn() ? torqueRaw : 0, dt);
        protect(dt);
        return;
    }
    // The core's load model in rad/s; m_omega is in steps/s along raw steps.
    ServoSpec spec = m_params.spec;
    const int accReg = m_ram[RegAcceleration];
    if (accReg > 0) // register 41: the position loop's own ramp, 100 steps/s² per unit
        spec.maxAcceleration = accReg * 100.0 * stepsToRad();
    const double fullSpeed = spec.noLoadSpeed / stepsToRad();
    const int speedReg = decodeSignMagnitude(std::uint16_t(regWord(RegGoalSpeed)), kSpeedSignBit);
    double share = torqueShare;
    // Braking into the goal or to a lower speed: the ramp of register 41, else the full torque
    // reversed over the inertia (the H-bridge brakes as hard as it drives).
    const double inertia = spec.inertia + loadInertia;
    const double brake = (spec.maxAcceleration > 0 ? spec.maxAcceleration
                                                   : (inertia > 0 ? spec.stallTorque * torqueShare / inertia : 0.0))
                         / stepsToRad();
    double vdes = 0;
    double target = 0;
    if (mode == ModeWheel) {
        vdes = std::copysign(std::min(fullSpeed, double(std::abs(speedReg))), speedReg);
    } else if (mode == ModePwm) {
        const double duty = std::clamp(decodeSignMagnitude(std::uint16_t(regWord(RegGoalTime)), kPwmSignBit) / 1000.0, -1.0, 1.0);
        vdes = fullSpeed * duty;
        share *= std::abs(duty); // the duty cycle scales the motor's voltage, and so its torque
    } else {
        target = m_activeGoal + offset();
        const double d = target - m_raw;
        const double topSpeed = speedReg != 0 ? std::min(fullSpeed, double(std::abs(speedReg))) : fullSpeed;
        if (std::abs(d) > 0.25)
            vdes = std::copysign(std::min(topSpeed, std::sqrt(2 * brake * std::abs(d))), d);
    }
    // Faster than asked in the asked direction (or holding, vdes = 0): brake. Otherwise the
    // motor drives toward vdes with the torque–speed line against the opposing load
    // (servoAcceleration()), at stall torque while still turning the other way (a reversal). A
    // load larger than the motor's torque stops it but does not turn it back: the 1:345 gearbox
    // is not back-driven by the finger (as the protections' hold on the palm relies on).
    const bool overspeed = vdes == 0 || ((m_omega > 0) == (vdes > 0) && std::abs(m_omega) > std::abs(vdes));
    if (!overspeed) {
        const double direction = vdes > 0 ? 1.0 : -1.0;
        const double opposing = -direction * torqueRaw;
        const double along = direction * m_omega; // speed along the driven direction, steps/s
        const double a = servoAcceleration(spec, along * stepsToRad(), opposing, loadInertia, share) / stepsToRad();
        m_omega = direction * std::clamp(along + a * dt, std::min(along, 0.0), std::abs(vdes));
    } else {
        m_omega += std::clamp(vdes - m_omega, -brake * dt, brake * dt);
    }
    const double before = m_raw;
    m_raw += m_omega * dt;
    if (!speedControlled && (target - before) * (target - m_raw) < 0) { // crossed the goal: settle on it
        m_raw = target;
        m_omega = 0;
    }
    refreshFeedback(torqueRaw, dt);
    protect(dt);
}

void SimServo::unload()
{
    m_ram[RegTorqueEnable] = 0;
    m_pending.clear();
    m_goalActive = false;
    m_omega = 0;
}

// The STS protections as the control table describes them (docs/protocol.md §2.6, §4.2):
// - overload: the delivered torque at or above register 36 (% of max) for register 35
//   (× 10 ms) holds the output to register 34 (% of max), status bit 5;
// - over-current: the current above register 28 (× 6.5 mA) for register 38 (× 10 ms) does
//   the same, status bit 3;
//   both end when torque is switched off or the load would be held with less than 90 % of
//   the protective torque (the finger no longer pushes back);
// - over-temperature: above register 13 (°C) the servo unloads (torque off, register 40
//   reads 0), status bit 2 while it stays above;
// - voltage outside registers 15…14 (0.1 V): status bit 0; unloads only if register 19 says so.
// Register 19 (unloading condition) enables each protection by the same bit as its status bit.
void SimServo::protect(double dt)
{
    const int enabled = m_ram[RegUnloadCondition];
    const double volts = m_ram[RegPresentVoltage] / 10.0;
    const bool voltageBad = volts < m_ram[RegMinVoltage] / 10.0 || volts > m_ram[RegMaxVoltage] / 10.0;
    const bool hot = m_temperature > m_ram[RegMaxTemperature];
    if (!torqueOn()) {
        m_overloadFor = m_overcurrentFor = 0;
        m_overloadTripped = m_overcurrentTripped = false;
    } else {
        const double protective = m_ram[RegProtectiveTorque] / 100.0;
        if (protectionActive() && std::abs(m_demandFraction) < 0.9 * protective)
            m_overloadTripped = m_overcurrentTripped = false;
        const bool overloaded = std::abs(m_loadFraction) * 100.0 >= m_ram[RegOverloadTorque];
        m_overloadFor = overloaded ? m_overloadFor + dt : 0.0;
        const bool overcurrent = m_current > regWord(RegProtectionCurrent) * kCurrentAmpsPerCount;
        m_overcurrentFor = overcurrent ? m_overcurrentFor + dt : 0.0;
        if ((enabled & StatusOverload) && m_overloadFor >= m_ram[RegProtectionTime] * 0.01)
            m_overloadTripped = true;
        if ((enabled & StatusOverCurrent) && m_overcurrentFor >= m_ram[RegOverCurrentTime] * 0.01)
            m_overcurrentTripped = true;
        if ((hot && (enabled & StatusOverheat)) || (voltageBad && (enabled & StatusVoltage)))
            unload();
    }
    int status = 0;
    status |= voltageBad ? StatusVoltage : 0;
    status |= hot ? StatusOverheat : 0;
    status |= m_overcurrentTripped ? StatusOverCurrent : 0;
    status |= m_overloadTripped ? StatusOverload : 0;
    m_ram[RegStatus] = std::uint8_t(status);
}

void SimServo::refreshFeedback(double torqueRaw, double dt)
{
    const long rounded = std::lround(m_raw);
    const int present = int(((rounded - offset()) % 4096 + 4096) % 4096);
    setWord(RegPresentPosition, std::uint16_t(present));
    const long speed = std::clamp(std::lround(m_omega), -32767L, 32767L);
    setWord(RegPresentSpeed, encodeSignMagnitude(int(speed), kSpeedSignBit).value_or(0));
    // The motor holds against the external torque, up to what it may deliver: load is the
    // delivered torque as a share of stall.
    m_demandFraction = torqueOn() ? -torqueRaw / m_params.spec.stallTorque : 0.0;
    const double limit = std::min(m_outputLimit, m_params.spec.stallTorque) / m_params.spec.stallTorque;
    m_loadFraction = torqueOn() ? std::clamp(m_demandFraction, -limit, limit) : 0.0;
    const int load = int(std::lround(m_loadFraction * 1000));
    setWord(RegPresentLoad, encodeSignMagnitude(load, kLoadSignBit).value_or(0));
    m_current = m_params.idleCurrent + std::abs(m_loadFraction) * m_params.stallCurrent;
    const double volts = m_params.supplyVoltage - m_params.sourceResistance * m_current;
    m_ram[RegPresentVoltage] = std::uint8_t(std::clamp(std::lround(volts * 10), 0L, 255L));
    if (dt > 0) {
        const double heat = m_current * m_current * m_params.windingResistance;
        const double steady = m_params.ambientTemperature + m_params.thermalResistance * heat;
        m_temperature += (steady - m_temperature) * std::min(1.0, dt / m_params.thermalTimeConstant);
    }
    m_ram[RegPresentTemperature] = std::uint8_t(std::clamp(std::lround(m_temperature), 0L, 255L));
    const bool moving = std::abs(m_omega) > 1.0 || !m_pending.empty();
    m_ram[RegMoving] = moving ? 1 : 0;
    const int currentCounts = int(std::lround(m_current / kCurrentAmpsPerCount));
    setWord(RegPresentCurrent, encodeSignMagnitude(std::min(currentCounts, 32767), kCurrentSignBit).value_or(0));
}

// ---- SimulatedHand ------------------------------------------------------------------------

SimulatedHand::SimulatedHand(const HandConfig &config)
    : m_config(config)
    , m_servos{SimServo(config.motors[0].id, config.motors[0].physical, config.motors[0].initialStep, config.servo),
               SimServo(config.motors[1].id, config.motors[1].physical, config.motors[1].initialStep, config.servo)}
    , m_rng(config.seed)
{
    for (std::size_t i = 0; i < 2; ++i) {
        const MotorSetup &m = m_config.motors[i];
        m_restLength[i] = evaluatePose(m.finger.geometry, m_servos[i].theta()).length;
        // At rest the tendon is taut at the fingers' preload.
        const Pose rest = evaluatePose(m.finger.geometry, m_servos[i].theta());
        const AxisLoad load = axisLoad(m.finger.load, m.finger.geometry.rA, 0, rest);
        m_tension[i] = load.tension;
        m_loadInertia[i] = load.inertia;
    }
    m_drift = m_config.flex.initialOffsetMv;
}

SimServo *SimulatedHand::servoById(int id)
{
    for (SimServo &s : m_servos)
        if (s.id() == id)
            return &s;
    return nullptr;
}

void SimulatedHand::advanceTo(double t)
{
    const double dt = m_config.step;
    while (m_time + dt <= t + 1e-12) {
        physicsStep(dt);
        m_time += dt;
        while (m_config.flex.rate > 0 && m_nextFlex <= m_time) {
            FlexSample s;
            s.time = m_nextFlex;
            std::normal_distribution<double> noise(0.0, m_config.flex.noiseMv);
            for (int i = 0; i < 2; ++i) {
                const FlexParams &f = m_config.flex;
                s.mv[i] = f.extendedMv + (f.flexedMv - f.extendedMv) * m_q[std::size_t(i)] + m_drift
                          + f.driftMvPerSecond * m_nextFlex + (f.noiseMv > 0 ? noise(m_rng) : 0.0);
            }
            m_flex.push_back(s);
            if (m_flex.size() > 200000) // nobody reads: keep the newest
                m_flex.erase(m_flex.begin(), m_flex.begin() + 100000);
            m_nextFlex += 1.0 / m_config.flex.rate;
        }
    }
}

void SimulatedHand::physicsStep(double dt)
{
    for (std::size_t i = 0; i < 2; ++i) {
        SimServo &s = m_servos[i];
        const FingerParams &f = m_config.motors[i].finger;
        const Pose before = evaluatePose(f.geometry, s.theta());
        const double torque = before.valid ? -m_tension[i] * f.geometry.rA * before.cosPhi : 0.0;
        const double goalBefore = s.hasPendingGoal() ? 1 : 0;
        const double lastGoal = s.lastAcceptedGoalTime();
        const double thetaBefore = s.theta();
        s.step(m_time + dt, dt, torque, m_loadInertia[i]);
        (void)goalBefore;
        // A goal that just became active starts a stroke (ground truth).
        const double activation = lastGoal + m_config.servo.spec.latency;
        if (lastGoal >= 0 && activation > m_time - 1e-12 && activation <= m_time + dt + 1e-12
            && std::abs(s.goalTheta() - thetaBefore) > kRadPerStep) {
            StrokeTruth st;
            st.motor = int(i);
            st.flexion = s.goalTheta() > thetaBefore;
            st.commandTime = lastGoal;
            st.motionStart = activation;
            m_strokes.push_back(st);
            m_openStroke[i] = int(m_strokes.size()) - 1;
        }

        const Pose pose = evaluatePose(f.geometry, s.theta());
        const double pull = pose.valid ? pose.length - m_restLength[i] : 0.0;
        const double qTendon = pull / f.palmPull;
        const double qBefore = m_q[i];
        const double qDecay = m_q[i] * std::exp(-dt / f.returnTimeConstant);
        if (qTendon >= qDecay && qTendon >= 0) {
            m_q[i] = std::min(qTendon, 1.0);
            // The core's finger load (the design predicts with the same), plus the palm pushing
            // back once the finger touches it; the capstan multiplies both on the way to the lever.
            const AxisLoad load = axisLoad(f.load, f.geometry.rA, pull, pose);
            const double pressed = pull - f.palmPull;
            const double palm = pressed > 0 ? std::max(0.0, f.palmStiffness * pressed + f.palmDamping * (pull - m_lastPull[i]) / dt) : 0.0;
            m_tension[i] = load.tension + f.load.capstan(pose.wrap) * palm;
            m_loadInertia[i] = load.inertia;
        } else {
            m_q[i] = std::max({qDecay, qTendon, 0.0});
            m_tension[i] = 0; // slack tendon: the finger returns on its own spring
            m_loadInertia[i] = 0;
        }
        m_lastPull[i] = pull;
        trackStrokes(int(i), qBefore, m_q[i]);

        if (m_openStroke[i] >= 0) {
            StrokeTruth &st = m_strokes[std::size_t(m_openStroke[i])];
            if (st.motorArrive < 0 && m_time + dt > st.motionStart + dt) {
                const double remaining = std::abs(s.goalTheta() - s.theta()) / kRadPerStep;
                const bool stalled = s.reg(RegMoving) == 0 && m_time + dt > st.motionStart + 0.005;
                if (remaining < 1.0 || stalled)
                    st.motorArrive = m_time + dt;
            }
        }
    }
}

void SimulatedHand::trackStrokes(int motor, double qBefore, double qAfter)
{
    const int open = m_openStroke[std::size_t(motor)];
    if (open < 0)
        return;
    StrokeTruth &st = m_strokes[std::size_t(open)];
    const double t0 = m_time;
    const double dt = m_config.step;
    const auto crossing = [&](double level) {
        return t0 + dt * (level - qBefore) / (qAfter - qBefore);
    };
    if (st.flexion) {
        if (st.fingerLeave < 0 && qBefore < kFlexLow && qAfter >= kFlexLow)
            st.fingerLeave = crossing(kFlexLow);
        if (st.fingerArrive < 0 && qBefore < kFlexHigh && qAfter >= kFlexHigh)
            st.fingerArrive = crossing(kFlexHigh);
    } else {
        if (st.fingerLeave < 0 && qBefore > kFlexHigh && qAfter <= kFlexHigh)
            st.fingerLeave = crossing(kFlexHigh);
        if (st.fingerArrive < 0 && qBefore > kFlexLow && qAfter <= kFlexLow)
            st.fingerArrive = crossing(kFlexLow);
    }
}

QByteArray SimulatedHand::applyFaults(const QByteArray &bytes)
{
    const FaultParams &f = m_config.faults;
    if (f.dropRate <= 0 && f.corruptRate <= 0)
        return bytes;
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::uniform_int_distribution<int> flip(1, 255);
    QByteArray out;
    out.reserve(bytes.size());
    for (char c : bytes) {
        if (f.dropRate > 0 && u(m_rng) < f.dropRate)
            continue;
        if (f.corruptRate > 0 && u(m_rng) < f.corruptRate)
            c = char(std::uint8_t(c) ^ std::uint8_t(flip(m_rng)));
        out.append(c);
    }
    return out;
}

void SimulatedHand::receive(const QByteArray &bytes, double t)
{
    if (!m_connected || bytes.isEmpty())
        return;
    const double byteTime = kBitsPerByte / double(m_config.baud);
    if (m_config.faults.echo) {
        const double end = std::max(t, m_rxWireFree) + bytes.size() * byteTime;
        m_output.push_back({end + m_config.faults.hostLatency, bytes});
    }
    const QByteArray wire = applyFaults(bytes);
    double tb = std::max(t, m_rxWireFree);
    // The firmware drops a partial frame after an idle gap, so a corrupted LEN byte cannot
    // swallow the requests that follow it.
    if (m_lastRxByte >= 0 && tb - m_lastRxByte > m_config.servo.rxIdleReset)
        m_parser.clear();
    for (char c : wire) {
        tb += byteTime;
        m_parser.feed(&c, 1);
        while (auto p = m_parser.next()) {
            advanceTo(tb);
            handlePacket(*p, tb);
        }
    }
    m_rxWireFree = tb + byteTime * (bytes.size() - wire.size());
    m_lastRxByte = m_rxWireFree;
}

void SimulatedHand::emitReply(const QByteArray &bytes, double start)
{
    const double byteTime = kBitsPerByte / double(m_config.baud);
    start = std::max(start, m_txWireFree);
    const double end = start + bytes.size() * byteTime;
    m_txWireFree = end;
    double when = end + m_config.faults.hostLatency + m_config.faults.extraDelay;
    if (m_config.faults.usbFrame > 0)
        when = std::ceil(when / m_config.faults.usbFrame - 1e-9) * m_config.faults.usbFrame;
    // Keep the queue ordered even when delays change between replies.
    if (!m_output.empty())
        when = std::max(when, m_output.back().time);
    m_output.push_back({when, applyFaults(bytes)});
}

void SimulatedHand::handlePacket(const Packet &p, double t)
{
    const bool broadcast = p.id == kBroadcastId;
    const auto instr = Instruction(p.code);
    // A servo set to another baud rate (register 6) sees only framing errors on this line.
    const auto hears = [this](const SimServo &s) { return baudForIndex(s.reg(RegBaudRate)) == m_config.baud; };
    std::vector<SimServo *> targets;
    for (SimServo &s : m_servos)
        if ((broadcast || s.id() == p.id) && hears(s))
            targets.push_back(&s);
    const auto replyStart = [this](const SimServo &s, double from) {
        return from + m_config.servo.turnaround + s.reg(RegReturnDelay) * 2e-6;
    };
    const auto answer = [&](std::vector<std::pair<QByteArray, double>> replies) {
        if (replies.empty())
            return;
        if (replies.size() > 1 && !broadcast) {
            // Two servos with one ID talk over each other: the wire ANDs their bits.
            QByteArray merged = replies[0].first;
            for (std::size_t k = 1; k < replies.size(); ++k)
                for (qsizetype j = 0; j < std::min(merged.size(), replies[k].first.size()); ++j)
                    merged[j] = char(merged[j] & replies[k].first[j]);
            emitReply(merged, replies[0].second);
            return;
        }
        for (const auto &[bytes, start] : replies)
            emitReply(bytes, start);
    };

    std::vector<std::pair<QByteArray, double>> replies;
    switch (instr) {
    case Instruction::Ping:
        if (!p.params.isEmpty())
            return;
        for (SimServo *s : targets)
            replies.emplace_back(statusPacket(std::uint8_t(s->id()), s->reg(RegStatus)), replyStart(*s, t));
        answer(replies);
        return;
    case Instruction::Read: {
        if (broadcast || p.params.size() != 2)
            return;
        const int address = std::uint8_t(p.params[0]);
        const int length = std::uint8_t(p.params[1]);
        if (length == 0 || length > 200)
            return;
        for (SimServo *s : targets)
            replies.emplace_back(statusPacket(std::uint8_t(s->id()), s->reg(RegStatus), s->read(address, length)),
                                 replyStart(*s, t));
        answer(replies);
        return;
    }
    case Instruction::Write:
    case Instruction::RegWrite: {
        if (p.params.isEmpty())
            return;
        const int address = std::uint8_t(p.params[0]);
        const QByteArray data = p.params.mid(1);
        for (SimServo *s : targets) {
            const int oldId = s->id();          // the ack comes from the old ID
            const int level = s->reg(RegResponseLevel);
            const double delay = instr == Instruction::Write ? s->write(address, data, t) : 0.0;
            if (instr == Instruction::RegWrite)
                s->regWrite(address, data);
            if (!broadcast && level >= 1)
                replies.emplace_back(statusPacket(std::uint8_t(oldId), s->reg(RegStatus)), replyStart(*s, t) + delay);
        }
        answer(replies);
        return;
    }
    case Instruction::Action:
        for (SimServo *s : targets) {
            s->action(t);
            if (!broadcast && s->reg(RegResponseLevel) >= 1)
                replies.emplace_back(statusPacket(std::uint8_t(s->id()), s->reg(RegStatus)), replyStart(*s, t));
        }
        answer(replies);
        return;
    case Instruction::Recovery:
        for (SimServo *s : targets) {
            s->recovery();
            if (!broadcast && s->reg(RegResponseLevel) >= 1)
                replies.emplace_back(statusPacket(std::uint8_t(s->id()), s->reg(RegStatus)),
                                     replyStart(*s, t) + m_config.servo.recoveryAckDelay);
        }
        answer(replies);
        return;
    case Instruction::SyncRead: {
        if (!broadcast || p.params.size() < 3)
            return;
        const int address = std::uint8_t(p.params[0]);
        const int length = std::uint8_t(p.params[1]);
        if (length == 0 || length > 200)
            return;
        const double byteTime = kBitsPerByte / double(m_config.baud);
        double from = t;
        for (qsizetype k = 2; k < p.params.size(); ++k) {
            SimServo *s = servoById(std::uint8_t(p.params[k]));
            if (!s || !hears(*s))
                continue; // a silent servo: the next one answers after the previous frame
            const QByteArray bytes = statusPacket(std::uint8_t(s->id()), s->reg(RegStatus), s->read(address, length));
            const double start = replyStart(*s, from);
            emitReply(bytes, start);
            from = start + bytes.size() * byteTime;
        }
        return;
    }
    case Instruction::SyncWrite: {
        if (!broadcast || p.params.size() < 2)
            return;
        const int address = std::uint8_t(p.params[0]);
        const int length = std::uint8_t(p.params[1]);
        if (length == 0 || (p.params.size() - 2) % (length + 1) != 0)
            return;
        for (qsizetype k = 2; k + length < p.params.size() + 1; k += length + 1) {
            if (SimServo *s = servoById(std::uint8_t(p.params[k])); s && hears(*s))
                s->write(address, p.params.mid(k + 1, length), t);
        }
        return;
    }
    }
}

std::optional<double> SimulatedHand::nextOutputTime() const
{
    if (!m_connected || m_output.empty())
        return std::nullopt;
    return m_output.front().time;
}

QByteArray SimulatedHand::takeOutput(double t)
{
    advanceTo(t);
    QByteArray out;
    while (!m_output.empty() && m_output.front().time <= t + 1e-12) {
        if (m_connected)
            out.append(m_output.front().bytes);
        m_output.pop_front();
    }
    return out;
}

std::vector<FlexSample> SimulatedHand::takeFlexSamples()
{
    std::vector<FlexSample> out;
    out.swap(m_flex);
    return out;
}

} // namespace dextra::sim
