// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/bus/buscontroller.h"
#include "dextra/bus/configbackup.h"

#include <QString>
#include <QStringList>

#include <functional>
#include <map>
#include <vector>

/**
 * Configuration backups against the live bus: reading every register of each servo, and
 * restoring registers from a backup through the BusController (so the soft-limit guard and
 * the calibration that follows ID and offset changes apply exactly as for the control table).
 */
namespace dextra {

/// Reads every register of each servo in `ids` (identify, then the table in two block reads).
/// `port` and the current UTC time go into the backup. Error naming the first servo that
/// does not answer or the read that failed.
Result<ConfigBackup> readConfigBackup(BusController &bus, const std::vector<int> &ids, const QString &port);
/// One servo's registers as it holds them now.
Result<ServoBackup> readServoBackup(BusController &bus, int id);

struct RestoreOptions
{
    /// Register names to restore; empty: every restorable register (isRestorableRegister()).
    QStringList only;
    /// Which live servo gets a backed-up servo's registers (backup ID → the ID it answers at
    /// now, e.g. after it was renumbered); the backup's ID where absent.
    std::map<int, int> liveIds;
    /// Only these backed-up servos; empty: all.
    std::vector<int> ids;
    /// Per backed-up servo, the register names to restore (a selection in a table); when not
    /// empty it replaces `only` and `ids`.
    std::map<int, QStringList> selection;
    /// The link's baud rate now: every servo is expected to answer at it.
    int linkBaud = 1000000;
    /// Called after each register written (or found equal), for progress bars.
    std::function<void(int done, int total)> progress;
};

/// Checks the options against the backup before anything is sent: unknown or read-only
/// register names, motion-state registers, servos the backup does not hold.
Status checkRestoreOptions(const ConfigBackup &backup, const RestoreOptions &options);

struct RestoredRegister
{
    int backupId = 0;      ///< the servo in the backup
    int liveId = 0;        ///< the ID it was written at
    const sts::Register *reg = nullptr;
    int before = 0;        ///< what the servo held
    int value = 0;         ///< written and read back
};

struct RestoreReport
{
    bool ok = false;
    QString error;                          ///< why it stopped (empty when ok)
    std::vector<RestoredRegister> written;  ///< in the order written, each confirmed by a read-back
    int unchanged = 0;                      ///< selected registers that already held the backup's value
    int linkBaud = 0;                       ///< the link's rate afterwards
    /// Per servo touched (by the ID it answers at afterwards): EEPROM lock read back as closed.
    std::map<int, bool> eepromLocked;
    /// One line for people: what was written, where it stopped, whether EEPROM is locked.
    QString summary() const;
};

/**
 * Restores the selected registers of each backed-up servo, one servo at a time: torque off
 * first (a changed limit, offset or mode would otherwise move the shaft under its held goal),
 * then every differing register in address order through BusController::writeRegister()
 * (EEPROM: unlock → write → lock → read back; RAM: write, read back). ID changes come after
 * every servo's other registers (then the servo is addressed by its new ID), baud changes last
 * (each servo from the rate the restore started at; the link follows the last one). On a
 * failure it stops, says which registers were written, and closes the EEPROM lock of the
 * servo it was writing where the bus still answers.
 */
RestoreReport restoreConfigBackup(BusController &bus, const ConfigBackup &backup, const RestoreOptions &options);

} // namespace dextra
