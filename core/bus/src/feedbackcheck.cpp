// SPDX-License-Identifier: GPL-3.0-or-later
#include "feedbackcheck.h"

#include "dextra/bus/controltable.h"
#include "dextra/bus/stsprotocol.h"
#include "dextra/common/servounits.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace dextra {

using namespace dextra::sts;

namespace {

/// The ST3025's no-load top speed in steps/s (0.12 s/60°, ≈ 5690 steps/s), its rating.
double topSpeedSteps()
{
    return st3025::kNoLoadSpeed / kRadPerStep;
}

constexpr double kMaxAccelerationRad = 900;   ///< rad/s²: 1.5 × the simulator's and the ST3025's limit at ACC 0
constexpr int kMaxLoad = 1000;                ///< 0.1 % PWM duty: 100 %
constexpr int kMaxVoltage = 180;              ///< 0.1 V; the ST3025 is rated to 12.6 V
constexpr int kMaxTemperature = 150;          ///< °C
constexpr double kLoadSlewPerSecond = 20000;  ///< 0.1 % units per s: full duty in 50 ms
constexpr double kVoltageSlewPerSecond = 2000; ///< 0.1 V per s
constexpr int kTemperatureStep = 1;           ///< °C
/// Tolerances grow with the time since the previous frame up to this; a larger real change
/// (frames were lost meanwhile) costs one more sample: the next frame agrees with this one.
constexpr double kMaxInterval = 0.002;
/// A servo that reads speed 0 in both frames is at rest: its position may dither by this
/// many steps and its load and current by this many units; a larger change (a push on the
/// finger) is taken from the next frame on.
constexpr int kRestPositionDither = 2;
constexpr int kRestJitter = 5;
constexpr int kMaxCurrent = 2000;             ///< 6.5 mA units: 13 A, three times a stall
constexpr double kCurrentSlewPerSecond = 15000; ///< 6.5 mA units per s: a stall's current in 50 ms

/// Registers holding a measured quantity, which may change between two frames; every other
/// feedback byte (async flag, status, moving, 67–68) must not.
bool measured(int reg)
{
    return (reg >= RegPresentPosition && reg <= RegPresentTemperature) || reg == RegPresentCurrent
           || reg == RegPresentCurrent + 1;
}

/// A field of `size` bytes at register `reg`, if the span [address, address + data) holds it.
std::optional<int> field(int address, const QByteArray &data, int reg, int size)
{
    if (reg < address || reg + size > address + data.size())
        return std::nullopt;
    const int offset = reg - address;
    return size == 2 ? int(wordAt(data, offset)) : int(std::uint8_t(data[offset]));
}

} // namespace

std::optional<QString> FeedbackCheck::outOfRange(int address, const QByteArray &data)
{
    const auto why = [](const char *name, int value) {
        return QCoreApplication::translate("dextra", "impossible %1 %2").arg(QLatin1String(name)).arg(value);
    };
    // Present position is reported in 0…4095 (angle feedback mode): the sign bit never set.
    if (auto p = field(address, data, RegPresentPosition, 2); p && *p > kStepsPerTurn - 1)
        return why("position", *p);
    if (auto v = field(address, data, RegPresentSpeed, 2);
        v && std::abs(decodeSignMagnitude(std::uint16_t(*v), kSpeedSignBit)) > 3 * topSpeedSteps())
        return why("speed", decodeSignMagnitude(std::uint16_t(*v), kSpeedSignBit));
    if (auto l = field(address, data, RegPresentLoad, 2);
        l && (*l >> (kLoadSignBit + 1) != 0 || std::abs(decodeSignMagnitude(std::uint16_t(*l), kLoadSignBit)) > kMaxLoad))
        return why("load", *l);
    if (auto u = field(address, data, RegPresentVoltage, 1); u && *u > kMaxVoltage)
        return why("voltage", *u);
    if (auto t = field(address, data, RegPresentTemperature, 1); t && *t > kMaxTemperature)
        return why("temperature", *t);
    if (auto c = field(address, data, RegPresentCurrent, 2);
        c && std::abs(decodeSignMagnitude(std::uint16_t(*c), kCurrentSignBit)) > kMaxCurrent)
        return why("current", *c);
    return std::nullopt;
}

bool FeedbackCheck::agreesWithPrevious(int id, int address, const QByteArray &data, double t)
{
    const auto it = m_previous.find(id);
    const bool known = it != m_previous.end();
    const Frame previous = known ? it->second : Frame{};
    m_previous[id] = Frame{address, data, t};
    if (!known)
        return false;
    const double dt = std::clamp(t - previous.time, 0.0, kMaxInterval);
    // Each field present in both frames must have changed by no more than it physically can.
    const auto within = [&](int reg, int size, int signBit, double limit) {
        const auto a = field(previous.address, previous.data, reg, size);
        const auto b = field(address, data, reg, size);
        if (!a || !b)
            return true;
        const int va = signBit > 0 ? decodeSignMagnitude(std::uint16_t(*a), signBit) : *a;
        const int vb = signBit > 0 ? decodeSignMagnitude(std::uint16_t(*b), signBit) : *b;
        return std::abs(vb - va) <= limit;
    };
    const int from = std::max(address, previous.address);
    const int to = std::min(address + int(data.size()), previous.address + int(previous.data.size()));
    for (int reg = std::max(from, int(RegPresentPosition)); reg < std::min(to, RegPresentCurrent + 2); ++reg)
        if (!measured(reg) && data[reg - address] != previous.data[reg - previous.address])
            return false;
    // The servo's speed comes from its encoder: a servo that reported rest cannot report
    // motion before its position has changed.
    const auto speedOf = [](int a, const QByteArray &d) { return field(a, d, RegPresentSpeed, 2); };
    const auto posOf = [](int a, const QByteArray &d) { return field(a, d, RegPresentPosition, 2); };
    if (speedOf(previous.address, previous.data) == 0 && posOf(address, data) && posOf(address, data) == posOf(previous.address, previous.data)
        && speedOf(address, data) && speedOf(address, data) != 0)
        return false;
    // Position and speed must tell the same story: the position moved by about the mean of
    // the two speeds times the time between them (plus what the acceleration limit allows).
    const auto p0 = posOf(previous.address, previous.data);
    const auto p1 = posOf(address, data);
    const auto v0 = speedOf(previous.address, previous.data);
    const auto v1 = speedOf(address, data);
    if (p0 && p1 && v0 && v1) {
        const double span = std::max(0.0, t - previous.time);
        const double meanSpeed = 0.5 * (decodeSignMagnitude(std::uint16_t(*v0), kSpeedSignBit)
                                        + decodeSignMagnitude(std::uint16_t(*v1), kSpeedSignBit));
        const double slack = kRestPositionDither + 0.5 * std::abs(meanSpeed) * span
                             + 0.5 * kMaxAccelerationRad / kRadPerStep * span * span;
        if (std::abs(double(*p1 - *p0) - meanSpeed * span) > slack)
            return false;
    }
    const bool atRest = speedOf(previous.address, previous.data) == 0 && speedOf(address, data) == 0;
    if (atRest)
        return within(RegPresentPosition, 2, 0, kRestPositionDither) && within(RegPresentLoad, 2, kLoadSignBit, kRestJitter)
               && within(RegPresentVoltage, 1, 0, 1) && within(RegPresentTemperature, 1, 0, kTemperatureStep)
               && within(RegPresentCurrent, 2, kCurrentSignBit, kRestJitter);
    return within(RegPresentPosition, 2, 0, 1.5 * topSpeedSteps() * dt + 1)
           && within(RegPresentSpeed, 2, kSpeedSignBit, kMaxAccelerationRad / kRadPerStep * dt + 20)
           && within(RegPresentLoad, 2, kLoadSignBit, kLoadSlewPerSecond * dt + 2)
           && within(RegPresentVoltage, 1, 0, kVoltageSlewPerSecond * dt + 1)
           && within(RegPresentTemperature, 1, 0, kTemperatureStep)
           && within(RegPresentCurrent, 2, kCurrentSignBit, kCurrentSlewPerSecond * dt + 2);
}

} // namespace dextra
