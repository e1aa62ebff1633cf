// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/bus/buscontroller.h"
#include "dextra/bus/datalogger.h"
#include "dextra/common/result.h"

#include <QString>

#include <deque>
#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace dextra {

/// What an alarm is about. Each servo has at most one alarm of each kind at a time.
enum class AlarmKind {
    Temperature, ///< at or above HealthThresholds::temperature
    Voltage,     ///< outside HealthThresholds::minVoltage…maxVoltage
    Stall,       ///< pushing at stall without moving for HealthThresholds::stallTime
    StatusBits,  ///< the servo reports a status/error bit (register 65, every reply's status byte)
    Silent,      ///< no intact reply for HealthThresholds::silentTime
    Protection,  ///< the protection guard acted on the servo (cleared by acknowledging it)
};

/// Stable names, as the CLI prints them and a log's events carry them.
QString alarmKindName(AlarmKind kind);

/**
 * When an alarm is raised. The defaults (docs/control.md §8) sit below the ST3025's own
 * protections (register 13: 70 °C; registers 35/36: 80 % for 2 s) so the user hears of trouble
 * before the servo acts on its own.
 */
struct HealthThresholds
{
    double temperature = 60;           ///< °C: alarm at or above (10 K below register 13's 70 °C)
    double temperatureHysteresis = 2;  ///< K below the threshold before it clears
    double minVoltage = 10.5;          ///< V: a 12 V supply that sags this far is failing (assumed)
    double maxVoltage = 13.0;          ///< V: above any 12 V supply at no load (the bench read 12.3 V)
    double voltageHysteresis = 0.2;    ///< V back inside the range before it clears
    int stallLoad = 750;               ///< |present load| (0.1 %) that counts as pushing at stall
    int stallSpeed = 20;               ///< … while slower than this, steps/s
    double stallTime = 1.0;            ///< s of that before the alarm (the palm hold acts after 0.3 s)
    double silentTime = 0.5;           ///< s without an intact reply from a servo that answered before

    /// Error naming the field, its value and the limit.
    Status validate() const;
};

enum class ProtectionAction {
    HoldingTorque, ///< limit the torque (register 48) to ProtectionOptions::holdingTorque
    TorqueOff,     ///< switch torque off (register 40 = 0)
};
QString protectionActionName(ProtectionAction action);
std::optional<ProtectionAction> protectionActionFromName(const QString &name);

/**
 * The protection guard's settings. On by default: a hand at an exhibition runs unattended for
 * hours. Two stages:
 * - the palm hold: a servo that has pushed at stall without moving for holdTime is given a
 *   goal `backoff` steps back from where it lies (against the load), repeated while it still
 *   pushes: a flexed finger stays on the palm held with the torque that takes;
 * - protection: a stall that outlasts stallTime (the hold did not relieve it, e.g. a finger
 *   blocked by an obstacle) or a temperature at or above maxTemperature drops the servo to
 *   the holding torque or switches its torque off (`action`), and says why.
 */
struct ProtectionOptions
{
    bool enabled = true;
    int holdLoad = 750;      ///< |load| (0.1 %): below the servo's over-current (≈ 73 %… 80 %) thresholds
    int holdSpeed = 20;      ///< steps/s
    double holdTime = 0.3;   ///< s at stall before the palm hold backs off
    int backoff = 5;         ///< steps back per hold
    double stallTime = 1.5;  ///< s of sustained stall before protection (the servo's own: 2 s)
    double maxTemperature = 65; ///< °C (5 K below the servo's own cut-off at register 13, 70 °C)
    ProtectionAction action = ProtectionAction::HoldingTorque;
    /// Register 48 (0.1 % of the stall torque) for HoldingTorque. 30 %: a servo held there
    /// settles at about 58 °C in the simulator's thermal model, below maxTemperature.
    int holdingTorque = 300;

    Status validate() const;
};

/// One alarm: raised when its condition began; listed while active or not yet acknowledged.
struct Alarm
{
    int id = 0;
    AlarmKind kind = AlarmKind::Temperature;
    double raisedAt = 0;      ///< s, the row time it was raised
    double value = 0;         ///< what raised it (°C, V, s, status bits, …)
    bool active = true;       ///< its condition still holds
    bool acknowledged = false;
    QString text;             ///< for the user: servo, what, the value and the limit
};

/// What the guard asks the bus to do for one servo.
struct GuardAction
{
    enum class Kind { BackOff, LimitTorque, TorqueOff, RestoreTorque };
    int id = 0;
    Kind kind = Kind::BackOff;
    int value = 0;            ///< BackOff: the goal step; LimitTorque / RestoreTorque: register 48
    QString reason;           ///< for the user and the log
};

/// One guard action as carried out on the bus.
struct GuardReport
{
    GuardAction action;
    bool sent = false;  ///< the bus took it (false: refused or unanswered; the message says why)
    QString event;      ///< for a log's event column, e.g. "hold 2 1704", "protect 1 torque-off"
    QString message;    ///< for the user
};

/// "alarm 2 temperature 61" for a log's event column.
QString alarmEvent(const Alarm &alarm);

/// What one update found.
struct HealthUpdate
{
    std::vector<GuardAction> actions;
    std::vector<Alarm> raised;   ///< alarms that began with this row
    bool changed = false;        ///< the alarm list changed (raised, cleared or acknowledged)
};

/**
 * Servo health and protection in one place: alarms with their thresholds and acknowledge,
 * and the protection guard (the palm hold included). The GUI (in the bus thread, BusWorker),
 * `dextra-cli log/jog/play` and the exhibition mode all run this one class on the samples
 * they already read. Pure logic on LogRows; apply() carries its actions out on a bus.
 */
class ServoGuard
{
public:
    explicit ServoGuard(HealthThresholds thresholds = {}, ProtectionOptions protection = {});

    const HealthThresholds &thresholds() const { return m_thresholds; }
    const ProtectionOptions &protection() const { return m_protection; }
    /// Settings in force from the next row; a stall in progress starts again.
    void setThresholds(const HealthThresholds &t);
    void setProtection(const ProtectionOptions &p);

    /// One sample row (lost samples neither start nor end a condition, but count as silence).
    HealthUpdate update(const LogRow &row);
    /// A new goal was sent to `id`: the palm hold's timer starts again (the servo may move).
    void goalSent(int id) { m_holdSince.erase(id); }

    /// Alarms active or not yet acknowledged, by servo and kind.
    std::vector<Alarm> alarms() const;
    std::optional<Alarm> alarm(int id, AlarmKind kind) const;
    /// Acknowledges one alarm; a cleared one goes, an active one stays listed until it clears.
    /// Acknowledging Protection re-arms the guard for that servo: a held torque is restored
    /// (the returned action). False when there is no such alarm.
    bool acknowledge(int id, AlarmKind kind, std::vector<GuardAction> *restore = nullptr);
    /// Acknowledges every alarm (returns the restores to apply).
    std::vector<GuardAction> acknowledgeAll();
    /// The servo is protected (held or torque off) until its Protection alarm is acknowledged.
    bool tripped(int id) const { return m_tripped.count(id) != 0; }

    /// Carries out `actions` on `bus` (a goal through the soft limits like every other): a
    /// report each. A refused back-off is left out (the protection stage still acts). Error
    /// only when the link was lost.
    Result<std::vector<GuardReport>> apply(BusController &bus, const std::vector<GuardAction> &actions);
    /// A new link: timers start again (alarms and protection in force stay until acknowledged).
    void linkReset();

private:
    void raise(HealthUpdate &u, int id, AlarmKind kind, double t, double value, const QString &text);
    void clear(HealthUpdate &u, int id, AlarmKind kind);
    void trip(HealthUpdate &u, int id, double t, double value, const QString &why, bool torqueOff = false);

    HealthThresholds m_thresholds;
    ProtectionOptions m_protection;
    std::map<std::pair<int, AlarmKind>, Alarm> m_alarms;
    std::map<int, double> m_holdSince;     ///< per ID: when the palm hold's stall began
    std::map<int, double> m_stallSince;    ///< per ID: when the sustained stall began
    std::map<int, double> m_lastIntact;    ///< per ID: time of its last intact sample
    std::map<int, int> m_torqueBefore;     ///< per ID: register 48 before the holding torque
    std::map<int, ProtectionAction> m_tripped;
};

/**
 * A bounded trend of one quantity: the last `span` seconds in `buckets` buckets (each the
 * min, mean and max of the samples that fell into it), so minutes of 500 Hz samples keep a
 * fixed size and show the extremes a plain decimation would drop.
 */
class HealthTrend
{
public:
    struct Point
    {
        double time = 0; ///< the bucket's start, s
        double min = 0;
        double mean = 0;
        double max = 0;
        int count = 0;
    };

    explicit HealthTrend(double span = 600, int buckets = 600);
    void add(double time, double value);
    void clear() { m_points.clear(); }
    const std::deque<Point> &points() const { return m_points; }
    double span() const { return m_span; }
    double bucketWidth() const { return m_width; }
    int capacity() const { return m_capacity; }

private:
    double m_span;
    int m_capacity;
    double m_width;
    std::deque<Point> m_points;
};

/// The quantities the health view plots.
enum class HealthQuantity { Temperature, Voltage, Load, Current };

/// Per servo and quantity, the trends of the samples that carried them.
class HealthTrends
{
public:
    explicit HealthTrends(double span = 600, int buckets = 600) : m_span(span), m_buckets(buckets) {}
    void add(const LogRow &row) { add(row, row.time); }
    /// The row as if taken at `time` (a caller whose clock runs on across loggers).
    void add(const LogRow &row, double time);
    double span() const { return m_span; }
    /// Null when no sample of that servo has come yet.
    const HealthTrend *trend(int id, HealthQuantity q) const;
    std::vector<int> ids() const;
    void clear() { m_trends.clear(); }

private:
    double m_span;
    int m_buckets;
    std::map<std::pair<int, HealthQuantity>, HealthTrend> m_trends;
};

/// A Full-block sync read of `ids` (position … current) as one row stamped `time`: the guard's
/// temperature and voltage where the logger reads less. Error only when the link was lost.
Result<LogRow> readHealthRow(BusController &bus, const std::vector<int> &ids, double time);

} // namespace dextra
