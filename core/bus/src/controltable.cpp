// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/bus/controltable.h"

#include "dextra/bus/stsprotocol.h"

#include <QCoreApplication>

#include <algorithm>

namespace dextra::sts {

namespace {

constexpr Area E = Area::Eeprom;
constexpr Area M = Area::Ram;
constexpr Access R = Access::ReadOnly;
constexpr Access W = Access::ReadWrite;

// docs/protocol.md §4.2/§4.3. ST3025 measured values replace the STS3215 defaults where known:
// model 6410 (regs 3–4), firmware 3.20, lock 1 at power-up; voltage limits for a 12 V part
// (an assumption: read them from the device).
const std::vector<Register> kTable = {
    {0, 1, E, R, "firmware_major", 3, 0, 255, -1, ""},
    {1, 1, E, R, "firmware_minor", 20, 0, 255, -1, ""},
    {3, 1, E, R, "model_low", kSt3025Model & 0xFF, 0, 255, -1, ""},
    {4, 1, E, R, "model_high", kSt3025Model >> 8, 0, 255, -1, ""},
    {5, 1, E, W, "id", 1, 0, 253, -1, ""},
    {6, 1, E, W, "baud_rate", 0, 0, 7, -1, "index"},
    {7, 1, E, W, "return_delay", 0, 0, 254, -1, "2 us"},
    {8, 1, E, W, "response_level", 1, 0, 1, -1, ""},
    {9, 2, E, W, "min_angle_limit", 0, 0, 4094, -1, "steps"},
    {11, 2, E, W, "max_angle_limit", 4095, 1, 4095, -1, "steps"},
    {13, 1, E, W, "max_temperature", 70, 0, 100, -1, "degC"},
    {14, 1, E, W, "max_voltage", 140, 0, 254, -1, "0.1 V"},
    {15, 1, E, W, "min_voltage", 45, 0, 254, -1, "0.1 V"},
    {16, 2, E, W, "max_torque", 1000, 0, 1000, -1, "0.1 %"},
    {18, 1, E, W, "phase", 12, 0, 254, -1, "bits"},
    {19, 1, E, W, "unloading_condition", 44, 0, 254, -1, "bits"},
    {20, 1, E, W, "led_alarm_condition", 47, 0, 254, -1, "bits"},
    {21, 1, E, W, "p_coefficient", 32, 0, 254, -1, ""},
    {22, 1, E, W, "d_coefficient", 32, 0, 254, -1, ""},
    {23, 1, E, W, "i_coefficient", 0, 0, 254, -1, ""},
    {24, 2, E, W, "min_startup_force", 16, 0, 1000, -1, "0.1 %"},
    {26, 1, E, W, "cw_dead_zone", 1, 0, 32, -1, "steps"},
    {27, 1, E, W, "ccw_dead_zone", 1, 0, 32, -1, "steps"},
    {28, 2, E, W, "protection_current", 500, 0, 511, -1, "6.5 mA"},
    {30, 1, E, W, "angular_resolution", 1, 1, 100, -1, ""},
    {31, 2, E, W, "position_offset", 0, -2047, 2047, kOffsetSignBit, "steps"},
    {33, 1, E, W, "operating_mode", 0, 0, 3, -1, ""},
    {34, 1, E, W, "protective_torque", 20, 0, 254, -1, "%"},
    {35, 1, E, W, "protection_time", 200, 0, 254, -1, "10 ms"},
    {36, 1, E, W, "overload_torque", 80, 0, 254, -1, "%"},
    {37, 1, E, W, "speed_p", 10, 0, 254, -1, ""},
    {38, 1, E, W, "overcurrent_time", 200, 0, 254, -1, "10 ms"},
    {39, 1, E, W, "speed_i", 10, 0, 254, -1, ""},
    {40, 1, M, W, "torque_enable", 0, 0, 128, -1, "0/1/128"},
    {41, 1, M, W, "acceleration", 0, 0, 254, -1, "100 steps/s^2"},
    {42, 2, M, W, "goal_position", 0, -32766, 32766, kPositionSignBit, "steps"},
    {44, 2, M, W, "goal_time", 0, 0, 1000, -1, "ms"},
    {46, 2, M, W, "goal_speed", 0, -32766, 32766, kSpeedSignBit, "steps/s"},
    {48, 2, M, W, "torque_limit", 1000, 0, 1000, -1, "0.1 %"},
    {55, 1, M, W, "lock", 1, 0, 1, -1, ""},
    {56, 2, M, R, "present_position", 0, -32767, 32767, kPositionSignBit, "steps"},
    {58, 2, M, R, "present_speed", 0, -32767, 32767, kSpeedSignBit, "steps/s"},
    {60, 2, M, R, "present_load", 0, -1000, 1000, kLoadSignBit, "0.1 %"},
    {62, 1, M, R, "present_voltage", 0, 0, 255, -1, "0.1 V"},
    {63, 1, M, R, "present_temperature", 0, 0, 255, -1, "degC"},
    {64, 1, M, R, "async_write_flag", 0, 0, 1, -1, ""},
    {65, 1, M, R, "servo_status", 0, 0, 255, -1, "bits"},
    {66, 1, M, R, "moving", 0, 0, 1, -1, ""},
    {69, 2, M, R, "present_current", 0, -32767, 32767, kCurrentSignBit, "6.5 mA"},
};

} // namespace

std::optional<std::uint16_t> Register::encode(int value) const
{
    if (signBit >= 0)
        return encodeSignMagnitude(value, signBit);
    const int maxRaw = size == 1 ? 0xFF : 0xFFFF;
    if (value < 0 || value > maxRaw)
        return std::nullopt;
    return std::uint16_t(value);
}

int Register::decode(std::uint16_t raw) const
{
    return signBit >= 0 ? decodeSignMagnitude(raw, signBit) : int(raw);
}

const std::vector<Register> &controlTable()
{
    return kTable;
}

const Register *findRegister(int address)
{
    const auto it = std::find_if(kTable.begin(), kTable.end(),
                                 [address](const Register &r) { return r.address == address; });
    return it == kTable.end() ? nullptr : &*it;
}

const Register *findRegister(const QString &name)
{
    const auto it = std::find_if(kTable.begin(), kTable.end(), [&name](const Register &r) {
        return name == QLatin1String(r.name);
    });
    return it == kTable.end() ? nullptr : &*it;
}

std::optional<QString> checkWrite(const Register &reg, int value)
{
    if (!reg.writable())
        return QCoreApplication::translate("dextra", "%1 (%2): read-only").arg(QLatin1String(reg.name)).arg(reg.address);
    if (!reg.inRange(value))
        return QCoreApplication::translate("dextra", "%1 (%2): %3 outside %4…%5")
            .arg(QLatin1String(reg.name))
            .arg(reg.address)
            .arg(value)
            .arg(reg.minimum)
            .arg(reg.maximum);
    return std::nullopt;
}

int baudForIndex(int index)
{
    static constexpr int bauds[] = {1000000, 500000, 250000, 128000, 115200, 76800, 57600, 38400};
    return index >= 0 && index < kBaudIndexCount ? bauds[index] : 0;
}

int indexForBaud(int baud)
{
    for (int i = 0; i < kBaudIndexCount; ++i)
        if (baudForIndex(i) == baud)
            return i;
    return -1;
}

std::optional<Feedback> decodeFeedback(const QByteArray &b)
{
    if (b.size() != kFeedbackLength)
        return std::nullopt;
    Feedback f;
    f.position = decodeSignMagnitude(wordAt(b, 0), kPositionSignBit);
    f.speed = decodeSignMagnitude(wordAt(b, 2), kSpeedSignBit);
    f.load = decodeSignMagnitude(wordAt(b, 4), kLoadSignBit);
    f.voltage = std::uint8_t(b[6]) / 10.0;
    f.temperature = std::uint8_t(b[7]);
    f.status = std::uint8_t(b[9]);
    f.moving = b[10] != 0;
    f.current = decodeSignMagnitude(wordAt(b, 13), kCurrentSignBit);
    return f;
}

} // namespace dextra::sts
