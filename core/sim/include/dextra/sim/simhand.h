// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/bus/flexsource.h"
#include "dextra/bus/speedtest.h"
#include "dextra/bus/stsparser.h"
#include "dextra/design/geometry.h"
#include "dextra/design/fingerload.h"
#include "dextra/common/servounits.h"
#include "dextra/design/servolibrary.h"

#include <QByteArray>

#include <array>
#include <cstdint>
#include <deque>
#include <optional>
#include <random>
#include <vector>

/**
 * The simulated Dextra hand: two ST3025 servos on one STS bus that answer the protocol
 * byte-exact, move with the dynamics of docs/model.md §8
 * and pull one finger each through the core's exact tendon kinematics.
 *
 * Time is a plain number of seconds on a clock the caller drives (advanceTo()); nothing here
 * sleeps or reads the wall clock, so tests are deterministic and run faster than real time.
 * SimTransport (simtransport.h) puts it behind the same Transport interface as a serial port,
 * and dextra-sim serves it on a pseudo-terminal in real time.
 */
namespace dextra::sim {

/// The ST3025 at 12 V from the core's servo library: the one copy of its datasheet figures.
ServoSpec builtHandServo();

/**
 * Per-servo dynamics. The motion is the core's load model (loadprediction.h: servoAcceleration(),
 * the torque–speed line over the reflected inertia), so the simulated hand and the design's
 * prediction move alike; defaults reproduce the paper's Sec. IV figures (see tests/sim).
 */
struct ServoParams
{
    ServoSpec spec = builtHandServo(); ///< speed, torque, latency, inertia; maxAcceleration applies when register 41 is 0
    double turnaround = 70e-6;         ///< request end → reply start, s (firmware), plus reg 7
    double eepromAckDelay = 0.004;     ///< extra ack delay of a persisted EEPROM write, s
    double recoveryAckDelay = 0.025;   ///< ack delay of RECOVERY (0x06), s
    double rxIdleReset = 0.0005;       ///< a partial request older than this is dropped, s
    double supplyVoltage = 12.3;       ///< V at no load
    double sourceResistance = 0.15;    ///< Ω: the supply sags with current
    double stallCurrent = 4.4;         ///< A
    double idleCurrent = 0.05;         ///< A
    double ambientTemperature = 27;    ///< °C
    double thermalResistance = 6;      ///< K/W
    double thermalTimeConstant = 120;  ///< s
    double windingResistance = 2.73;   ///< Ω (I²R heating)
};

/// One finger on one tendon (docs/model.md §8.3: q = pulled length / ΔL, clipped by the palm).
struct FingerParams
{
    Geometry geometry;                 ///< Table III
    double palmPull = 0.03131;         ///< ΔL: pull at which the finger touches the palm, m
    double returnTimeConstant = 0.033; ///< elastic return of the slack finger, s
    FingerLoad load = FingerLoad::singleFinger(); ///< the taut tendon's tension and moving mass (fingerload.h)
    /// N/m of tendon stretch past the palm (assumed). Stiff enough that the palm hold's 5-step
    /// back-off from a stall on the palm holds below the servo's over-current threshold (≈ 73 %).
    double palmStiffness = 15000;
    /// N·s/m: the finger pad's loss on the palm (assumed). Overdamped with the motor's inertia,
    /// so the motor creeps onto its stall on the palm instead of overshooting into it (the gearbox
    /// is not back-driven, so an overshoot would stay).
    double palmDamping = 600;
};

/// Flex sensor on the finger: mV monotone in q, with noise and slow drift.
struct FlexParams
{
    double rate = 1000;          ///< samples/s
    double extendedMv = 1200;    ///< reading at q = 0
    double flexedMv = 2600;      ///< reading at q = 1
    double noiseMv = 2.0;        ///< Gaussian σ
    double driftMvPerSecond = 0.5;
    double initialOffsetMv = 0; ///< the offset between runs the paper saw
};

/// Fault injection on the bus (both directions) and the link.
struct FaultParams
{
    double dropRate = 0;       ///< probability a byte is lost
    double corruptRate = 0;    ///< probability a byte is altered (XOR with a random non-zero value)
    double extraDelay = 0;     ///< added to every reply, s
    bool echo = false;         ///< the adapter echoes every byte the host sends
    double hostLatency = 0;    ///< adapter/USB delay of received data, s
    double usbFrame = 0;       ///< if > 0, received data is delivered on multiples of this, s
};


struct MotorSetup
{
    int id = 1;
    MotorCalibration physical;  ///< raw encoder step (offset 0) ↔ θ_A of the real lever
    int initialStep = kCentreStep;
    FingerParams finger;
};

struct HandConfig
{
    std::array<MotorSetup, 2> motors;
    ServoParams servo;
    FlexParams flex;
    FaultParams faults;
    double step = 0.0002;       ///< physics integration step, s
    int baud = 1000000;
    std::uint32_t seed = 1;

    /// The built hand: IDs 1 and 2, default calibrations, resting at the published
    /// firmware's extension positions (2185 and 1932).
    static HandConfig builtHand();
};


/// One motion the simulator performed, with its true timings (seconds on the sim clock).
struct StrokeTruth
{
    int motor = 0;              ///< 0 or 1
    bool flexion = true;        ///< goal increases θ_A
    double commandTime = 0;     ///< the goal write was complete (last byte on the wire)
    double motionStart = -1;    ///< first motion: commandTime + latency
    double motorArrive = -1;    ///< first time within 1 step of the goal (or stalled)
    double fingerLeave = -1;    ///< q crossed kFlexLow upward (flexion) / kFlexHigh downward
    double fingerArrive = -1;   ///< q crossed kFlexHigh upward / kFlexLow downward
};


/// One servo: control table memory, EEPROM lock, torque and the motor's state.
class SimServo
{
public:
    SimServo(int id, const MotorCalibration &physical, int initialStep, const ServoParams &params);

    int id() const { return m_ram[5]; }
    std::uint8_t reg(int address) const { return m_ram[std::size_t(address)]; }
    int regWord(int address) const;
    bool torqueOn() const { return m_ram[40] == 1; }
    double rawPosition() const { return m_raw; }         ///< physical steps (no offset)
    double theta() const { return m_physical.stepToTheta(m_raw); }
    int offset() const;
    /// Power cycle: RAM to defaults, EEPROM from its persisted copy (writes made while
    /// locked are lost), the shaft stays where it is.
    void powerCycle();

    /// Applies one WRITE (or ACTION of a REG_WRITE) at time `t`. Returns the ack delay.
    double write(int address, const QByteArray &data, double t);
    QByteArray read(int address, int length) const;
    void regWrite(int address, const QByteArray &data);
    bool action(double t);
    void recovery();

    /// Advances the motor by dt under the external torque `torqueTheta` (N·m acting on θ_A) with
    /// `loadInertia` (kg·m²) of the load coupled to the shaft.
    void step(double t, double dt, double torqueTheta, double loadInertia = 0);
    double goalTheta() const;
    bool hasPendingGoal() const { return !m_pending.empty(); }
    double lastAcceptedGoalTime() const { return m_lastGoalTime; }
    /// Overload or over-current protection has tripped: the output is held to register 34.
    bool protectionActive() const { return m_overloadTripped || m_overcurrentTripped; }
    double temperature() const { return m_temperature; }
    void setTemperature(double celsius) { m_temperature = celsius; } ///< for tests

private:
    void resetRam();
    void refreshFeedback(double torqueRaw, double dt);
    /// The protections of registers 13–15, 19, 28 and 34–38 (see the .cpp) and register 65.
    void protect(double dt);
    void unload();
    void setWord(int address, std::uint16_t v);
    int clampGoal(int goal) const;

    ServoParams m_params;
    MotorCalibration m_physical;
    std::array<std::uint8_t, 87> m_ram{};
    std::array<std::uint8_t, 40> m_persisted{};
    double m_raw = kCentreStep; ///< continuous physical position, steps
    double m_omega = 0;         ///< rad/s in θ_A
    int m_activeGoal = 0;       ///< goal register value in effect (after latency)
    bool m_goalActive = false;
    struct Pending { double time; int goal; };
    std::deque<Pending> m_pending;
    std::optional<std::pair<int, QByteArray>> m_regWrite;
    double m_lastGoalTime = -1;
    double m_temperature = 27;
    double m_current = 0;
    double m_outputLimit = 0;      ///< N·m the motor may deliver now (torque limit, protection)
    double m_loadFraction = 0;     ///< delivered torque / stall torque, signed along raw steps
    double m_demandFraction = 0;   ///< external torque / stall torque (what holding would take)
    double m_overloadFor = 0;      ///< s the load has been at or above register 36
    double m_overcurrentFor = 0;   ///< s the current has been above register 28
    bool m_overloadTripped = false;
    bool m_overcurrentTripped = false;
};

class SimulatedHand
{
public:
    explicit SimulatedHand(const HandConfig &config = HandConfig::builtHand());

    double now() const { return m_time; }
    /// Runs the physics up to time t (monotone; earlier times are ignored).
    void advanceTo(double t);

    /// Bytes from the host, starting on the wire at time t (each byte takes 10 bits).
    void receive(const QByteArray &bytes, double t);
    /// Earliest time reply bytes become available, or nullopt.
    std::optional<double> nextOutputTime() const;
    /// Every byte available at time t (runs the physics up to t first).
    QByteArray takeOutput(double t);

    /// Flex samples produced up to now (drained), on the sim clock.
    std::vector<FlexSample> takeFlexSamples();
    /// Finger flexion q ∈ [0, 1] (ground truth).
    double flexion(int motor) const { return m_q[std::size_t(motor)]; }
    double tendonTension(int motor) const { return m_tension[std::size_t(motor)]; }

    SimServo &servo(int motor) { return m_servos[std::size_t(motor)]; }
    const SimServo &servo(int motor) const { return m_servos[std::size_t(motor)]; }
    SimServo *servoById(int id);

    HandConfig &config() { return m_config; }
    /// The host's UART rate: bytes take 10 bits at it, and only servos whose register 6 selects
    /// it take part (like a real bus, where the others see framing errors).
    void setLineBaud(int baud) { m_config.baud = baud; }
    int lineBaud() const { return m_config.baud; }
    FaultParams &faults() { return m_config.faults; }
    /// Disconnect the link (unplug): no byte goes in or out until reconnected.
    void setConnected(bool on) { m_connected = on; }
    bool connected() const { return m_connected; }

    /// True timings of every motion so far.
    const std::vector<StrokeTruth> &strokes() const { return m_strokes; }
    double trueLatency() const { return m_config.servo.spec.latency; }

    /// Requests the sim could not parse (bad checksum etc.), for tests.
    const sts::ParserCounters &requestCounters() const { return m_parser.counters(); }

private:
    void handlePacket(const sts::Packet &p, double t);
    void emitReply(const QByteArray &bytes, double start);
    QByteArray applyFaults(const QByteArray &bytes);
    void physicsStep(double dt);
    void trackStrokes(int motor, double qBefore, double qAfter);

    HandConfig m_config;
    std::array<SimServo, 2> m_servos;
    std::array<double, 2> m_q{0, 0};
    std::array<double, 2> m_tension{0, 0};
    std::array<double, 2> m_loadInertia{0, 0}; ///< finger mass reflected to the shaft while taut
    std::array<double, 2> m_lastPull{0, 0};    ///< tendon pulled at the last step, m (palm damping)
    std::array<double, 2> m_restLength{0, 0};
    std::array<int, 2> m_openStroke{-1, -1};
    double m_time = 0;
    double m_rxWireFree = 0;    ///< host → servo wire busy until
    double m_lastRxByte = -1;   ///< end of the last request byte
    double m_txWireFree = 0;    ///< servo → host wire busy until
    sts::PacketParser m_parser{sts::PacketParser::Mode::Instruction};
    struct Chunk { double time; QByteArray bytes; };
    std::deque<Chunk> m_output;
    std::vector<FlexSample> m_flex;
    double m_nextFlex = 0;
    double m_drift = 0;
    std::vector<StrokeTruth> m_strokes;
    std::mt19937 m_rng;
    bool m_connected = true;
};

} // namespace dextra::sim
