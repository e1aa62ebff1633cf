// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/bus/controltable.h"
#include "dextra/common/result.h"

#include <QByteArray>
#include <QString>

#include <optional>
#include <vector>

/**
 * A servo configuration backup: every register of the control table (controlTable()) of each
 * servo on the bus, as the servos reported it, with its model, firmware and ID and the date.
 * The file is JSON, format `dextra-servo-backup`, version 1 (README, "Other file formats");
 * parseConfigBackup() refuses anything damaged naming the field, the value and the limit, and
 * parse → serialise → parse gives the same backup.
 */
namespace dextra {

inline constexpr char kConfigBackupFormatName[] = "dextra-servo-backup";
constexpr int kConfigBackupFormatVersion = 1;

/// One register of one servo: its decoded value (sign applied), address and name from the table.
struct BackedUpRegister
{
    const sts::Register *reg = nullptr;
    int value = 0;

    bool operator==(const BackedUpRegister &) const = default;
};

struct ServoBackup
{
    int id = 0;            ///< the ID it answered at (its register 5)
    int model = 0;         ///< registers 3–4 (6410 for the ST3025)
    int firmwareMajor = 0; ///< register 0
    int firmwareMinor = 0; ///< register 1
    /// Every register of controlTable(), in its order.
    std::vector<BackedUpRegister> registers;

    /// The value of the register at `address`, if the backup holds it.
    std::optional<int> value(int address) const;
    bool operator==(const ServoBackup &) const = default;
};

struct ConfigBackup
{
    QString date;  ///< UTC, ISO 8601 ("2026-12-15T08:00:00Z")
    QString port;  ///< the link it was read over ("sim", "/dev/ttyACM0"); informative
    std::vector<ServoBackup> servos;

    const ServoBackup *servo(int id) const;
    bool operator==(const ConfigBackup &) const = default;
};

/// A servo's backup from its register values (by address, as read): fills model, firmware
/// and ID from their registers. Error when a register of the table is missing.
Result<ServoBackup> servoBackupFromRegisters(const std::vector<std::pair<int, int>> &addressValues);

QByteArray serializeConfigBackup(const ConfigBackup &backup);
Result<ConfigBackup> parseConfigBackup(const QByteArray &json);
/// Atomic: a failure leaves any old file untouched.
Status saveConfigBackup(const ConfigBackup &backup, const QString &path);
/// The error starts with the path.
Result<ConfigBackup> loadConfigBackup(const QString &path);

/// Configuration is what a servo keeps or is told: the EEPROM and the writable RAM registers.
/// The measurements (present position, load, …) are backed up but never compared or restored.
bool isConfigurationRegister(const sts::Register &reg);
/// What a restore may write: writable configuration, except the motion state it must not
/// replay (torque_enable, goal_position) and the lock, which the restore itself manages.
bool isRestorableRegister(const sts::Register &reg);

/// A configuration register whose value differs between two backups of one servo ID; a side
/// without that servo has no value.
struct RegisterDifference
{
    int id = 0;
    const sts::Register *reg = nullptr;
    std::optional<int> left;
    std::optional<int> right;

    bool operator==(const RegisterDifference &) const = default;
};

/// Servos matched by ID; every configuration register that differs, by servo then address.
std::vector<RegisterDifference> diffConfigBackups(const ConfigBackup &left, const ConfigBackup &right);

} // namespace dextra
