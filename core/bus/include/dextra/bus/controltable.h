// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

#include <cstdint>
#include <optional>
#include <vector>

/**
 * The ST3025 (STS3215-class) control table, docs/protocol.md §4: every named register with
 * its address, size, area (EEPROM or RAM), access, range and unit. Defaults are the
 * STS3215 table's except where the ST3025 was measured (lock 1 at power-up, model 6410,
 * firmware 3.20, voltage limits for a 12 V part).
 */
namespace dextra::sts {

enum class Area { Eeprom, Ram };
enum class Access { ReadOnly, ReadWrite };

enum Reg : std::uint8_t {
    RegFirmwareMajor = 0,
    RegFirmwareMinor = 1,
    RegModelLow = 3,
    RegModelHigh = 4,
    RegId = 5,
    RegBaudRate = 6,
    RegReturnDelay = 7,
    RegResponseLevel = 8,
    RegMinAngle = 9,
    RegMaxAngle = 11,
    RegMaxTemperature = 13,
    RegMaxVoltage = 14,
    RegMinVoltage = 15,
    RegMaxTorque = 16,
    RegPhase = 18,
    RegUnloadCondition = 19,
    RegLedAlarm = 20,
    RegPGain = 21,
    RegDGain = 22,
    RegIGain = 23,
    RegMinStartForce = 24,
    RegCwDeadZone = 26,
    RegCcwDeadZone = 27,
    RegProtectionCurrent = 28,
    RegAngularResolution = 30,
    RegOffset = 31,
    RegMode = 33,
    RegProtectiveTorque = 34,
    RegProtectionTime = 35,
    RegOverloadTorque = 36,
    RegSpeedP = 37,
    RegOverCurrentTime = 38,
    RegSpeedI = 39,
    RegTorqueEnable = 40,
    RegAcceleration = 41,
    RegGoalPosition = 42,
    RegGoalTime = 44,
    RegGoalSpeed = 46,
    RegTorqueLimit = 48,
    RegLock = 55,
    RegPresentPosition = 56,
    RegPresentSpeed = 58,
    RegPresentLoad = 60,
    RegPresentVoltage = 62,
    RegPresentTemperature = 63,
    RegAsyncFlag = 64,
    RegStatus = 65,
    RegMoving = 66,
    RegPresentCurrent = 69,
};

constexpr int kEepromEnd = 40;      ///< addresses below are EEPROM
constexpr int kTableSize = 87;      ///< addresses 0…86 exist in the simulator
constexpr int kFeedbackAddress = 56;
constexpr int kFeedbackLength = 15; ///< 56…70: position, speed, load, V, T, async, status, moving, current
constexpr int kTorqueCalibrate = 128; ///< reg 40 = 128: the present position becomes 2048
constexpr int kSt3025Model = 6410;

/// Register 33 (docs/protocol.md §4.5): only in position mode does a goal mean a position.
enum OperatingMode : std::uint8_t {
    ModePosition = 0, ///< goal position (42) is an absolute step
    ModeWheel = 1,    ///< constant speed: goal speed (46, sign bit 15) in steps/s, positions ignored
    ModePwm = 2,      ///< open loop: goal time (44) holds the duty in 0.1 % (sign bit 10)
    ModeStep = 3,     ///< goal position (42) is a relative move in steps
};

struct Register
{
    std::uint8_t address = 0;
    std::uint8_t size = 1;      ///< 1 or 2 bytes (little-endian)
    Area area = Area::Ram;
    Access access = Access::ReadWrite;
    const char *name = "";      ///< stable identifier, e.g. "goal_position"
    int defaultValue = 0;       ///< decoded value (sign applied)
    int minimum = 0;            ///< decoded range, inclusive
    int maximum = 0;
    int signBit = -1;           ///< sign-magnitude bit, −1 if unsigned
    const char *unit = "";      ///< "steps", "0.1 V", …

    bool writable() const { return access == Access::ReadWrite; }
    bool inRange(int value) const { return value >= minimum && value <= maximum; }
    /// Raw register bytes for a decoded value (sign-magnitude when signBit ≥ 0).
    std::optional<std::uint16_t> encode(int value) const;
    int decode(std::uint16_t raw) const;
};

/// All named registers, by address.
const std::vector<Register> &controlTable();
/// The register starting at `address`, or nullptr.
const Register *findRegister(int address);
const Register *findRegister(const QString &name);

/**
 * Checks that `value` may be written to `reg`: writable and inside its range. The error text
 * names register, value and range, e.g. "goal_position (42): 40000 outside −32766…32766".
 */
std::optional<QString> checkWrite(const Register &reg, int value);

/// Baud indices of reg 6: 0 (1 Mbaud, the fastest) … 7 (38400).
constexpr int kBaudIndexCount = 8;
/// Baud index (reg 6) → baud rate, Feetech column of docs/protocol.md §4.4; 0 for an unknown index.
int baudForIndex(int index);
int indexForBaud(int baud); ///< −1 if none

/// The decoded feedback block (one READ/SYNC_READ of 56, 15).
struct Feedback
{
    int position = 0;   ///< steps
    int speed = 0;      ///< steps/s
    int load = 0;       ///< 0.1 % duty
    double voltage = 0; ///< V
    int temperature = 0;///< °C
    int status = 0;
    bool moving = false;
    int current = 0;    ///< raw counts (≈ 6.5 mA)
};
std::optional<Feedback> decodeFeedback(const QByteArray &block15);

} // namespace dextra::sts
