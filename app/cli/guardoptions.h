// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/bus/servohealth.h"

#include <QCommandLineParser>
#include <QJsonArray>

#include <optional>

namespace dextra {
class DataLogger;
}

namespace dextra::cli {

/// The health alarms' and the protection guard's options, shared by log, jog and play.
void addGuardOptions(QCommandLineParser &p);
/// Reads them into `guard` (defaults where absent). Exit code after a usage error.
std::optional<int> guardFromOptions(const QCommandLineParser &p, ServoGuard &guard);

/**
 * The guard on a command's own bus: each row through ServoGuard, alarms and what the guard
 * did printed on stderr ("dextra-cli: alarm: …", "dextra-cli: protection: …") and, when a log
 * is written, added to it as events. Collects both for the command's JSON.
 */
class CliGuard
{
public:
    CliGuard(ServoGuard &guard, BusController &bus, DataLogger *log = nullptr) : m_guard(guard), m_bus(bus), m_log(log) {}
    /// False when the link was lost while acting (the error is then in linkError()).
    bool feed(const LogRow &row);
    QString linkError() const { return m_linkError; }
    /// Every alarm raised and every action taken, in order, for the JSON summary.
    QJsonArray alarms() const { return m_alarms; }
    QJsonArray actions() const { return m_actions; }

private:
    ServoGuard &m_guard;
    BusController &m_bus;
    DataLogger *m_log;
    QString m_linkError;
    QJsonArray m_alarms;
    QJsonArray m_actions;
};

} // namespace dextra::cli
