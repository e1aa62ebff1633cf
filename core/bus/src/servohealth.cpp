// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/bus/servohealth.h"

#include "dextra/bus/controltable.h"
#include "dextra/bus/stsprotocol.h"

#include <QCoreApplication>
#include <QStringList>

#include <cmath>
#include <cstdlib>

namespace dextra {

namespace {

/// "name: value unit is outside lo…hi unit" when it is, for the validators.
std::optional<QString> outside(const char *name, double value, double lo, double hi, const QString &unit)
{
    if (std::isfinite(value) && value >= lo && value <= hi)
        return std::nullopt;
    return QCoreApplication::translate("dextra", "%1: %2 %3 is outside %4…%5 %3").arg(QLatin1String(name)).arg(value).arg(unit).arg(lo).arg(hi);
}

std::optional<QString> firstOf(std::initializer_list<std::optional<QString>> checks)
{
    for (const auto &c : checks)
        if (c)
            return c;
    return std::nullopt;
}

/// The status bits the servo may report (bit 7 is never valid, bit 6 undefined).
constexpr int kStatusBitsMask = 0x3F;

} // namespace

QString alarmKindName(AlarmKind kind)
{
    switch (kind) {
    case AlarmKind::Temperature: return QStringLiteral("temperature");
    case AlarmKind::Voltage: return QStringLiteral("voltage");
    case AlarmKind::Stall: return QStringLiteral("stall");
    case AlarmKind::StatusBits: return QStringLiteral("status");
    case AlarmKind::Silent: return QStringLiteral("silent");
    case AlarmKind::Protection: return QStringLiteral("protection");
    }
    return {};
}

QString protectionActionName(ProtectionAction action)
{
    return action == ProtectionAction::TorqueOff ? QStringLiteral("torque-off") : QStringLiteral("hold");
}

std::optional<ProtectionAction> protectionActionFromName(const QString &name)
{
    if (name == QLatin1String("hold"))
        return ProtectionAction::HoldingTorque;
    if (name == QLatin1String("torque-off"))
        return ProtectionAction::TorqueOff;
    return std::nullopt;
}

Status HealthThresholds::validate() const
{
    const QString c = QStringLiteral("°C"), k = QStringLiteral("K"), v = QStringLiteral("V"), s = QStringLiteral("s");
    if (auto why = firstOf({outside("alarm-temperature", temperature, 20, 100, c),
                            outside("temperature hysteresis", temperatureHysteresis, 0, 20, k),
                            outside("min-voltage", minVoltage, 0, 25.4, v),
                            outside("max-voltage", maxVoltage, 0, 25.4, v),
                            outside("voltage hysteresis", voltageHysteresis, 0, 2, v),
                            outside("stall-load", stallLoad, 1, 1000, QStringLiteral("× 0.1 %")),
                            outside("stall-speed", stallSpeed, 1, 4000, QStringLiteral("steps/s")),
                            outside("stall-alarm-time", stallTime, 0.01, 3600, s),
                            outside("silent-time", silentTime, 0.01, 60, s)}))
        return Error{*why};
    if (minVoltage >= maxVoltage)
        return Error{QCoreApplication::translate("dextra", "min-voltage: %1 V must be below max-voltage %2 V").arg(minVoltage).arg(maxVoltage)};
    return Ok{};
}

Status ProtectionOptions::validate() const
{
    const QString s = QStringLiteral("s");
    if (auto why = firstOf({outside("hold-load", holdLoad, 1, 1000, QStringLiteral("× 0.1 %")),
                            outside("hold-speed", holdSpeed, 1, 4000, QStringLiteral("steps/s")),
                            outside("hold-time", holdTime, 0.01, 60, s),
                            outside("backoff", backoff, 1, 100, QStringLiteral("steps")),
                            outside("stall-time", stallTime, 0.01, 3600, s),
                            outside("max-temperature", maxTemperature, 20, 100, QStringLiteral("°C")),
                            outside("holding-torque", holdingTorque, 0, 1000, QStringLiteral("× 0.1 %"))}))
        return Error{*why};
    return Ok{};
}

ServoGuard::ServoGuard(HealthThresholds thresholds, ProtectionOptions protection)
    : m_thresholds(thresholds)
    , m_protection(protection)
{
}

void ServoGuard::setThresholds(const HealthThresholds &t)
{
    m_thresholds = t;
    m_stallSince.clear();
}

void ServoGuard::setProtection(const ProtectionOptions &p)
{
    m_protection = p;
    m_holdSince.clear();
    m_stallSince.clear();
}

void ServoGuard::raise(HealthUpdate &u, int id, AlarmKind kind, double t, double value, const QString &text)
{
    auto it = m_alarms.find({id, kind});
    if (it != m_alarms.end() && it->second.active)
        return;
    Alarm a;
    a.id = id;
    a.kind = kind;
    a.raisedAt = t;
    a.value = value;
    a.text = text;
    m_alarms[{id, kind}] = a;
    u.raised.push_back(a);
    u.changed = true;
}

void ServoGuard::clear(HealthUpdate &u, int id, AlarmKind kind)
{
    auto it = m_alarms.find({id, kind});
    if (it == m_alarms.end() || !it->second.active)
        return;
    if (it->second.acknowledged)
        m_alarms.erase(it);
    else
        it->second.active = false; // listed until acknowledged: a passing fault is not forgotten
    u.changed = true;
}

void ServoGuard::trip(HealthUpdate &u, int id, double t, double value, const QString &why, bool torqueOff)
{
    if (!m_protection.enabled || tripped(id))
        return;
    const ProtectionAction action = torqueOff ? ProtectionAction::TorqueOff : m_protection.action;
    m_tripped[id] = action;
    m_holdSince.erase(id);
    m_stallSince.erase(id);
    GuardAction a;
    a.id = id;
    if (action == ProtectionAction::TorqueOff) {
        a.kind = GuardAction::Kind::TorqueOff;
        a.reason = QCoreApplication::translate("dextra", "servo %1: %2; protection switched its torque off (acknowledge the alarm, then switch torque on)")
                       .arg(id).arg(why);
    } else {
        a.kind = GuardAction::Kind::LimitTorque;
        a.value = m_protection.holdingTorque;
        a.reason = QCoreApplication::translate("dextra", "servo %1: %2; protection limited its torque to %3 % (acknowledge the alarm to restore it)")
                       .arg(id).arg(why).arg(m_protection.holdingTorque / 10.0);
    }
    u.actions.push_back(a);
    raise(u, id, AlarmKind::Protection, t, value, a.reason);
}

HealthUpdate ServoGuard::update(const LogRow &row)
{
    HealthUpdate u;
    const double t = row.time;
    for (const ServoSample &s : row.servos) {
        const int id = s.id;
        if (!s.ok) {
            // A lost sample says nothing about load or heat, but a servo that answered before
            // and has been silent for silentTime has gone (a cable, its power).
            const auto last = m_lastIntact.find(id);
            if (last != m_lastIntact.end() && t - last->second >= m_thresholds.silentTime) {
                const QString text = QCoreApplication::translate("dextra", "servo %1: no intact reply for %2 s (gone from the bus? check its cable and power)")
                                         .arg(id).arg(t - last->second, 0, 'f', 1);
                raise(u, id, AlarmKind::Silent, t, t - last->second, text);
                // Torque off, not a holding torque: nothing can be read back from it.
                trip(u, id, t, t - last->second, QCoreApplication::translate("dextra", "no intact reply for %1 s").arg(t - last->second, 0, 'f', 1), true);
            }
            continue;
        }
        m_lastIntact[id] = t;
        clear(u, id, AlarmKind::Silent);

        const int bits = s.status & kStatusBitsMask;
        if (bits)
            raise(u, id, AlarmKind::StatusBits, t, bits,
                  QCoreApplication::translate("dextra", "servo %1 reports status 0x%2: %3").arg(id).arg(bits, 2, 16, QLatin1Char('0')).arg(sts::statusBitsText(std::uint8_t(bits))));
        else
            clear(u, id, AlarmKind::StatusBits);

        if (s.full) {
            const HealthThresholds &h = m_thresholds;
            if (s.temperature >= h.temperature)
                raise(u, id, AlarmKind::Temperature, t, s.temperature,
                      QCoreApplication::translate("dextra", "servo %1: temperature %2 °C, at or above the alarm threshold %3 °C")
                          .arg(id).arg(s.temperature).arg(h.temperature));
            else if (s.temperature < h.temperature - h.temperatureHysteresis)
                clear(u, id, AlarmKind::Temperature);
            if (s.voltage < h.minVoltage || s.voltage > h.maxVoltage)
                raise(u, id, AlarmKind::Voltage, t, s.voltage,
                      QCoreApplication::translate("dextra", "servo %1: supply %2 V, outside %3…%4 V")
                          .arg(id).arg(s.voltage, 0, 'f', 1).arg(h.minVoltage, 0, 'f', 1).arg(h.maxVoltage, 0, 'f', 1));
            else if (s.voltage >= h.minVoltage + h.voltageHysteresis && s.voltage <= h.maxVoltage - h.voltageHysteresis)
                clear(u, id, AlarmKind::Voltage);
            if (s.temperature >= m_protection.maxTemperature)
                trip(u, id, t, s.temperature,
                     QCoreApplication::translate("dextra", "temperature %1 °C reached the protection limit %2 °C").arg(s.temperature).arg(m_protection.maxTemperature));
        }

        // Sustained stall: pushing at stall load; ends only when the load eases (the palm
        // hold's small back-offs move the shaft briefly, a new goal does not relieve a blocked
        // finger either, so neither restarts it).
        const bool pushing = std::abs(s.load) >= m_thresholds.stallLoad;
        const bool stalled = pushing && std::abs(s.speed) < m_thresholds.stallSpeed;
        if (!pushing) {
            m_stallSince.erase(id);
            clear(u, id, AlarmKind::Stall);
        } else if (stalled || m_stallSince.count(id)) {
            const double since = m_stallSince.try_emplace(id, t).first->second;
            const double lasted = t - since;
            if (lasted >= m_thresholds.stallTime)
                raise(u, id, AlarmKind::Stall, t, lasted,
                      QCoreApplication::translate("dextra", "servo %1: pushing at stall (load %2 %) for %3 s").arg(id).arg(std::abs(s.load) / 10.0).arg(lasted, 0, 'f', 1));
            if (lasted >= m_protection.stallTime)
                trip(u, id, t, lasted, QCoreApplication::translate("dextra", "stalled for %1 s (limit %2 s)").arg(lasted, 0, 'f', 1).arg(m_protection.stallTime));
        }

        // The palm hold (only while protection is on and has not acted on this servo).
        if (!m_protection.enabled || tripped(id))
            continue;
        const bool holdStall = std::abs(s.load) >= m_protection.holdLoad && std::abs(s.speed) < m_protection.holdSpeed;
        if (!holdStall) {
            m_holdSince.erase(id);
            continue;
        }
        const auto [it, fresh] = m_holdSince.try_emplace(id, t);
        if (!fresh && t - it->second >= m_protection.holdTime) {
            GuardAction a;
            a.id = id;
            a.kind = GuardAction::Kind::BackOff;
            a.value = s.position - (s.load > 0 ? m_protection.backoff : -m_protection.backoff);
            a.reason = QCoreApplication::translate("dextra", "Servo %1 pushed at stall without moving: it now holds step %2, a little back from where it "
                          "lies, with the torque that takes instead of pressing on and heating up.")
                           .arg(id).arg(a.value);
            u.actions.push_back(a);
            m_holdSince.erase(it);
        }
    }
    return u;
}

std::vector<Alarm> ServoGuard::alarms() const
{
    std::vector<Alarm> out;
    for (const auto &[key, a] : m_alarms)
        out.push_back(a);
    return out;
}

std::optional<Alarm> ServoGuard::alarm(int id, AlarmKind kind) const
{
    const auto it = m_alarms.find({id, kind});
    if (it == m_alarms.end())
        return std::nullopt;
    return it->second;
}

bool ServoGuard::acknowledge(int id, AlarmKind kind, std::vector<GuardAction> *restore)
{
    auto it = m_alarms.find({id, kind});
    if (it == m_alarms.end())
        return false;
    if (kind == AlarmKind::Protection) {
        // Re-arms the guard: the user has seen why it acted.
        const auto t = m_tripped.find(id);
        if (t != m_tripped.end() && t->second == ProtectionAction::HoldingTorque && restore) {
            GuardAction a;
            a.id = id;
            a.kind = GuardAction::Kind::RestoreTorque;
            const auto before = m_torqueBefore.find(id);
            a.value = before != m_torqueBefore.end() ? before->second : 1000;
            a.reason = QCoreApplication::translate("dextra", "servo %1: protection acknowledged; torque limit back to %2 %").arg(id).arg(a.value / 10.0);
            restore->push_back(a);
        }
        m_tripped.erase(id);
        m_alarms.erase(it);
        return true;
    }
    if (it->second.active)
        it->second.acknowledged = true;
    else
        m_alarms.erase(it);
    return true;
}

std::vector<GuardAction> ServoGuard::acknowledgeAll()
{
    std::vector<GuardAction> restore;
    std::vector<std::pair<int, AlarmKind>> keys;
    for (const auto &[key, a] : m_alarms)
        keys.push_back(key);
    for (const auto &[id, kind] : keys)
        acknowledge(id, kind, &restore);
    return restore;
}

QString alarmEvent(const Alarm &alarm)
{
    const QString value = alarm.kind == AlarmKind::StatusBits ? QStringLiteral("0x%1").arg(int(alarm.value), 2, 16, QLatin1Char('0'))
                                                              : QString::number(alarm.value, 'g', 4);
    return QStringLiteral("alarm %1 %2 %3").arg(alarm.id).arg(alarmKindName(alarm.kind), value);
}

void ServoGuard::linkReset()
{
    m_holdSince.clear();
    m_stallSince.clear();
    m_lastIntact.clear();
}

Result<std::vector<GuardReport>> ServoGuard::apply(BusController &bus, const std::vector<GuardAction> &actions)
{
    std::vector<GuardReport> done;
    const sts::Register *torqueLimit = sts::findRegister(sts::RegTorqueLimit);
    for (const GuardAction &a : actions) {
        Status s = Ok{};
        GuardReport r;
        r.action = a;
        switch (a.kind) {
        case GuardAction::Kind::BackOff:
            s = bus.setGoal(a.id, a.value);
            if (!s && !bus.linkLost())
                continue; // e.g. past the soft limits: the protection stage remains
            r.event = QStringLiteral("hold %1 %2").arg(a.id).arg(a.value);
            break;
        case GuardAction::Kind::LimitTorque:
            if (auto before = bus.readRegister(a.id, *torqueLimit); before && *before > a.value)
                m_torqueBefore[a.id] = *before;
            s = bus.writeRegister(a.id, *torqueLimit, a.value);
            r.event = QStringLiteral("protect %1 torque-limit %2").arg(a.id).arg(a.value);
            break;
        case GuardAction::Kind::RestoreTorque:
            s = bus.writeRegister(a.id, *torqueLimit, a.value);
            m_torqueBefore.erase(a.id);
            r.event = QStringLiteral("restore %1 torque-limit %2").arg(a.id).arg(a.value);
            break;
        case GuardAction::Kind::TorqueOff:
            s = bus.setTorque(a.id, false);
            r.event = QStringLiteral("protect %1 torque-off").arg(a.id);
            break;
        }
        if (!s && bus.linkLost())
            return s.error();
        r.sent = bool(s);
        r.message = s ? a.reason : QCoreApplication::translate("dextra", "%1 — but it could not be sent: %2").arg(a.reason, s.errorString());
        if (!s)
            r.event += QStringLiteral(" unsent");
        done.push_back(r);
    }
    return done;
}

// ---- trends -------------------------------------------------------------------------------

HealthTrend::HealthTrend(double span, int buckets)
    : m_span(span > 0 ? span : 600)
    , m_capacity(std::max(1, buckets))
    , m_width(m_span / m_capacity)
{
}

void HealthTrend::add(double time, double value)
{
    if (!std::isfinite(time) || !std::isfinite(value))
        return;
    const double start = std::floor(time / m_width) * m_width;
    if (!m_points.empty() && start < m_points.back().time)
        m_points.clear(); // time ran back: a new recording
    if (m_points.empty() || start > m_points.back().time) {
        m_points.push_back({start, value, value, value, 1});
    } else {
        Point &p = m_points.back();
        p.min = std::min(p.min, value);
        p.max = std::max(p.max, value);
        p.mean += (value - p.mean) / ++p.count;
    }
    while (m_points.size() > std::size_t(m_capacity) || m_points.front().time <= start - m_span)
        m_points.pop_front();
}

void HealthTrends::add(const LogRow &row, double time)
{
    const auto put = [&](int id, HealthQuantity q, double value) {
        auto it = m_trends.find({id, q});
        if (it == m_trends.end())
            it = m_trends.emplace(std::pair{id, q}, HealthTrend(m_span, m_buckets)).first;
        it->second.add(time, value);
    };
    for (const ServoSample &s : row.servos) {
        if (!s.ok)
            continue;
        put(s.id, HealthQuantity::Load, s.load / 10.0);
        if (!s.full)
            continue;
        put(s.id, HealthQuantity::Temperature, s.temperature);
        put(s.id, HealthQuantity::Voltage, s.voltage);
        put(s.id, HealthQuantity::Current, s.current);
    }
}

const HealthTrend *HealthTrends::trend(int id, HealthQuantity q) const
{
    const auto it = m_trends.find({id, q});
    return it == m_trends.end() ? nullptr : &it->second;
}

std::vector<int> HealthTrends::ids() const
{
    std::vector<int> out;
    for (const auto &[key, trend] : m_trends)
        if (out.empty() || out.back() != key.first)
            out.push_back(key.first);
    return out;
}

Result<LogRow> readHealthRow(BusController &bus, const std::vector<int> &ids, double time)
{
    auto items = bus.syncRead(sts::kFeedbackAddress, sts::kFeedbackLength, ids);
    if (!items)
        return items.error();
    LogRow row;
    row.time = time;
    for (const SyncReadItem &item : *items)
        row.servos.push_back(sampleFromSyncRead(item, sts::kFeedbackLength, bus));
    return row;
}

} // namespace dextra
