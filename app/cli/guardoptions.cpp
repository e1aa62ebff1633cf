// SPDX-License-Identifier: GPL-3.0-or-later
#include "guardoptions.h"

#include "cli.h"
#include "json.h"
#include "options.h"

#include <QJsonObject>

#include <cstdio>

namespace dextra::cli {

namespace {

const QString kNoProtection = QStringLiteral("no-protection");
const QString kAction = QStringLiteral("protection-action");
const QString kStallTime = QStringLiteral("stall-time");
const QString kMaxTemperature = QStringLiteral("max-temperature");
const QString kHoldingTorque = QStringLiteral("holding-torque");
const QString kAlarmTemperature = QStringLiteral("alarm-temperature");
const QString kMinVoltage = QStringLiteral("min-voltage");
const QString kMaxVoltage = QStringLiteral("max-voltage");

void say(const char *what, const QString &text)
{
    warn(QString::fromUtf8(what) + QStringLiteral(": ") + text);
}

} // namespace

void addGuardOptions(QCommandLineParser &p)
{
    const ProtectionOptions po;
    const HealthThresholds h;
    p.addOption({kNoProtection, QStringLiteral("Turn the protection guard off (alarms are still reported).")});
    p.addOption({kAction, QStringLiteral("What protection does: hold (limit the torque) or torque-off (default hold)."), QStringLiteral("WHAT")});
    p.addOption({kStallTime, QStringLiteral("Seconds of sustained stall before protection acts (default %1).").arg(po.stallTime), QStringLiteral("S")});
    p.addOption({kMaxTemperature, QStringLiteral("Temperature at which protection acts, °C (default %1).").arg(po.maxTemperature), QStringLiteral("C")});
    p.addOption({kHoldingTorque, QStringLiteral("Holding torque, %% of the stall torque (default %1).").arg(po.holdingTorque / 10.0), QStringLiteral("PERCENT")});
    p.addOption({kAlarmTemperature, QStringLiteral("Temperature alarm threshold, °C (default %1).").arg(h.temperature), QStringLiteral("C")});
    p.addOption({kMinVoltage, QStringLiteral("Voltage alarm below this, V (default %1).").arg(h.minVoltage), QStringLiteral("V")});
    p.addOption({kMaxVoltage, QStringLiteral("Voltage alarm above this, V (default %1).").arg(h.maxVoltage), QStringLiteral("V")});
}

std::optional<int> guardFromOptions(const QCommandLineParser &p, ServoGuard &guard)
{
    ProtectionOptions po = guard.protection();
    HealthThresholds h = guard.thresholds();
    po.enabled = !p.isSet(kNoProtection);
    if (p.isSet(kAction)) {
        const auto a = protectionActionFromName(p.value(kAction));
        if (!a)
            return fail(ExitUsage, QStringLiteral("--%1: expected hold or torque-off, got '%2'").arg(kAction, p.value(kAction)));
        po.action = *a;
    }
    const auto number = [&](const QString &name, double &target) -> bool {
        if (!p.isSet(name))
            return true;
        const auto v = doubleOption(p, name);
        if (v)
            target = *v;
        return bool(v);
    };
    double holding = po.holdingTorque / 10.0;
    if (!number(kStallTime, po.stallTime) || !number(kMaxTemperature, po.maxTemperature) || !number(kHoldingTorque, holding)
        || !number(kAlarmTemperature, h.temperature) || !number(kMinVoltage, h.minVoltage) || !number(kMaxVoltage, h.maxVoltage))
        return ExitUsage;
    if (!(holding >= 0 && holding <= 100))
        return fail(ExitUsage, QStringLiteral("--%1: %2 % is outside 0…100 %").arg(kHoldingTorque).arg(holding));
    po.holdingTorque = int(std::lround(holding * 10));
    if (Status s = po.validate(); !s)
        return fail(ExitUsage, QStringLiteral("--%1").arg(s.errorString()));
    if (Status s = h.validate(); !s)
        return fail(ExitUsage, QStringLiteral("--%1").arg(s.errorString()));
    guard.setProtection(po);
    guard.setThresholds(h);
    return std::nullopt;
}

void GuardReport::alarm(const Alarm &a)
{
    if (a.kind != AlarmKind::Protection) // its action is printed below, with the same words
        say("alarm", a.text);
    m_alarms.append(QJsonObject{{QStringLiteral("id"), a.id},
                                {QStringLiteral("kind"), alarmKindName(a.kind)},
                                {QStringLiteral("value"), number(a.value)},
                                {QStringLiteral("time_s"), number(a.raisedAt)},
                                {QStringLiteral("text"), a.text}});
}

void GuardReport::action(const dextra::GuardReport &r)
{
    say(r.action.kind == GuardAction::Kind::BackOff ? "hold" : "protection", r.message);
    m_actions.append(QJsonObject{{QStringLiteral("id"), r.action.id},
                                 {QStringLiteral("event"), r.event},
                                 {QStringLiteral("sent"), r.sent},
                                 {QStringLiteral("text"), r.message}});
}

} // namespace dextra::cli
