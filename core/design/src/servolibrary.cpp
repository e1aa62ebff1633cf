// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/design/servolibrary.h"

#include "dextra/common/servounits.h"

#include <QCoreApplication>

#include <array>
#include <cmath>
#include <numbers>

namespace dextra {

namespace {

constexpr double kNewtonMetresPerKgCm = 0.0980665;

double speedFromSecondsPer60(double seconds) { return (std::numbers::pi / 3) / seconds; }

/*
 * The ST3025's reflected inertia, fitted (not measured): with it the load model reproduces the
 * paper's 54 ms limit-to-limit flexion and the +13 ms / +4 ms of the multi-finger measurement
 * (Sec. IV, Fig. 9). It is what a ~1e-7 kg·m² rotor looks like through the 1:345 gearbox
 * (× 345² ≈ 1.2e5). Its mechanical time constant J·ω₀/τ_s is ≈ 27 ms.
 */
constexpr double kSt3025Inertia = 0.012; // kg·m²
constexpr double kSt3025StallTorque = st3025::kStallKgCm * kNewtonMetresPerKgCm;
const double kSt3025NoLoadSpeed = speedFromSecondsPer60(st3025::kSecondsPer60Degrees);

/*
 * Models whose inertia is not known get the ST3025's mechanical time constant J·ω₀/τ_s
 * (unconfirmed assumption: the STS family shares the 1:345 gearbox and the motor class).
 */
double inertiaLikeSt3025(double stallTorque, double noLoadSpeed)
{
    return kSt3025Inertia * (stallTorque / noLoadSpeed) / (kSt3025StallTorque / kSt3025NoLoadSpeed);
}

struct Entry
{
    const char *model;
    double ratedVoltage;     // V
    double minVoltage;       // V
    double maxVoltage;       // V
    double secondsPer60;     // s/60° at ratedVoltage, no load
    double stallKgCm;        // kg·cm at ratedVoltage
    double latency;          // s
    int stepsPerTurn;
    double inertia;          // kg·m², 0: inertiaLikeSt3025
};

/*
 * Sources (also in the README, "Load model"):
 * - ST3025: the paper (0.12 s/60° at 12 V, 40 kg·cm, 18 ms latency measured, Sec. IV) and the
 *   Waveshare ST3025 wiki (12 V, 4096-step magnetic encoder). Supply range 9–12.6 V: unconfirmed.
 * - STS3215-12V (Feetech STS3215 C018, 1:345): 30 kg·cm and 0.222 s/60° (45 rpm) at 12 V, as
 *   quoted from the Feetech datasheet by Robonine's STS3215 test
 *   (robonine.com/testing-of-feetech-sts3215-servomotor-backlash-repeatability-and-torque) and
 *   SO-ARM100 GitHub issue 134 (which also gives a 4–14 V range). Range 9–12.6 V here: unconfirmed.
 * - STS3215-7.4V (C001): 19.5 kg·cm, 0.222 s/60° at 7.4 V, range 6–8.4 V: unconfirmed
 *   (retailers' listings; no datasheet found).
 * - STS3032: 4.5 kg·cm, 0.09 s/60° at 6 V, range 4.8–7.4 V: unconfirmed.
 * - SCS0009: 2.3 kg·cm, 0.10 s/60° at 6 V, range 4.8–6 V, potentiometer of 1024 steps over
 *   300° (≈ 1229 per turn): unconfirmed.
 * - Latency of all but the ST3025: unconfirmed, taken as the ST3025's 18 ms (same firmware family).
 * - custom: the ST3025's figures at any voltage in 3–24 V, not scaled. Per-figure overrides are
 *   not implemented yet (the design file names only the model and the voltage).
 */
const std::array<Entry, 6> kEntries{{
    {"ST3025", st3025::kRatedVoltage, 9.0, 12.6, st3025::kSecondsPer60Degrees, st3025::kStallKgCm, 0.018, 4096, kSt3025Inertia},
    {"STS3215-7.4V", 7.4, 6.0, 8.4, 0.222, 19.5, 0.018, 4096, 0},
    {"STS3215-12V", 12.0, 9.0, 12.6, 0.222, 30.0, 0.018, 4096, 0},
    {"STS3032", 6.0, 4.8, 7.4, 0.09, 4.5, 0.018, 4096, 0},
    {"SCS0009", 6.0, 4.8, 6.0, 0.10, 2.3, 0.018, 1229, 0},
    {"custom", st3025::kRatedVoltage, 3.0, 24.0, st3025::kSecondsPer60Degrees, st3025::kStallKgCm, 0.018, 4096, kSt3025Inertia},
}};

} // namespace

double ServoSpec::torqueAt(double omega) const
{
    if (!(noLoadSpeed > 0) || !(omega < noLoadSpeed))
        return 0;
    if (omega <= 0)
        return stallTorque;
    return stallTorque * (1 - omega / noLoadSpeed);
}

QStringList servoModels()
{
    QStringList names;
    for (const Entry &e : kEntries)
        names << QString::fromLatin1(e.model);
    return names;
}

Result<ServoSpec> servoSpec(const QString &model, double voltage)
{
    for (const Entry &e : kEntries) {
        if (model != QLatin1String(e.model))
            continue;
        if (!std::isfinite(voltage) || voltage < e.minVoltage || voltage > e.maxVoltage)
            return Error{QCoreApplication::translate("dextra", "servo %1: voltage must be in [%2, %3] V, got %4")
                             .arg(model).arg(e.minVoltage).arg(e.maxVoltage).arg(voltage)};
        ServoSpec s;
        s.model = model;
        s.voltage = voltage;
        s.ratedVoltage = e.ratedVoltage;
        s.minVoltage = e.minVoltage;
        s.maxVoltage = e.maxVoltage;
        // A DC motor's no-load speed and stall torque both grow about linearly with the voltage
        // (back-EMF and stall current ∝ V); the "custom" figures are taken as given.
        const double scale = model == QLatin1String("custom") ? 1.0 : voltage / e.ratedVoltage;
        s.noLoadSpeed = speedFromSecondsPer60(e.secondsPer60) * scale;
        s.stallTorque = e.stallKgCm * kNewtonMetresPerKgCm * scale;
        s.latency = e.latency;
        s.stepsPerTurn = e.stepsPerTurn;
        s.inertia = e.inertia > 0 ? e.inertia
                                  : inertiaLikeSt3025(e.stallKgCm * kNewtonMetresPerKgCm,
                                                      speedFromSecondsPer60(e.secondsPer60));
        s.maxAcceleration = 0; // the firmware's register 41 = 0: no limit of its own
        return s;
    }
    return Error{QCoreApplication::translate("dextra", "servo model must be one of %1, got \"%2\"")
                     .arg(servoModels().join(QStringLiteral(", ")), model)};
}

} // namespace dextra
