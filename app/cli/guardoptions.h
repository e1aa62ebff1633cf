// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/bus/servohealth.h"
#include "dextra/bus/session.h"

#include <QCommandLineParser>
#include <QJsonArray>

#include <optional>

namespace dextra::cli {

/// The health alarms' and the protection guard's options, shared by log, jog and play.
void addGuardOptions(QCommandLineParser &p);
/// Reads them into `guard` (defaults where absent). Exit code after a usage error.
std::optional<int> guardFromOptions(const QCommandLineParser &p, ServoGuard &guard);

/**
 * What the protection guard of a command's bus session reported: each alarm and each action
 * printed on stderr ("dextra-cli: alarm: …", "dextra-cli: hold: …", "dextra-cli: protection:
 * …") as it happens, and collected for the command's JSON. The session itself adds them to a
 * log it writes. One report for the commands that run a session themselves (jog, log) and the
 * kiosk, whose session runs in the bus thread (alarm() and action() from its signals).
 */
class GuardReport : public BusSession::Observer
{
public:
    void alarmRaised(const Alarm &alarm) override { this->alarm(alarm); }
    void guardActed(const dextra::GuardReport &report) override { action(report); }

    void alarm(const Alarm &alarm);
    void action(const dextra::GuardReport &report);
    /// Every alarm raised and every action taken, in order, for the JSON summary.
    QJsonArray alarms() const { return m_alarms; }
    QJsonArray actions() const { return m_actions; }

private:
    QJsonArray m_alarms;
    QJsonArray m_actions;
};

} // namespace dextra::cli
