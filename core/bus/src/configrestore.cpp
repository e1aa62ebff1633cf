// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/bus/configrestore.h"

#include "dextra/bus/stsprotocol.h"

#include <QCoreApplication>
#include <QDateTime>

#include <algorithm>
#include <set>

namespace dextra {

using namespace dextra::sts;

namespace {

/// The table read in blocks the servo answers in one reply each: EEPROM, then RAM.
constexpr std::pair<int, int> kBlocks[] = {{0, kEepromEnd}, {kEepromEnd, RegPresentCurrent + 2 - kEepromEnd}};

/// Reads the lock register and closes it when it reads open; true when it reads closed.
bool ensureLocked(BusController &bus, int id)
{
    const Register &lock = *findRegister(RegLock);
    if (auto v = bus.readRegister(id, lock); v && *v == 1)
        return true;
    (void)bus.write(id, RegLock, QByteArray(1, 1), true, bus.options().slowTimeout);
    auto v = bus.readRegister(id, lock);
    return v && *v == 1;
}

bool restoresServo(const RestoreOptions &o, int id)
{
    if (!o.selection.empty())
        return o.selection.count(id) > 0;
    return o.ids.empty() || std::find(o.ids.begin(), o.ids.end(), id) != o.ids.end();
}

struct ServoPlan
{
    const ServoBackup *backup = nullptr;
    int liveId = 0;
    ServoBackup live; ///< what it held before the restore
};

} // namespace

Result<ServoBackup> readServoBackup(BusController &bus, int id)
{
    std::vector<std::pair<int, int>> values;
    for (const auto &[start, length] : kBlocks) {
        auto block = bus.read(id, start, length);
        if (!block)
            return Error{QCoreApplication::translate("dextra", "servo %1: reading registers %2…%3 failed: %4").arg(id).arg(start).arg(start + length - 1).arg(block.errorString())};
        for (const Register &reg : controlTable()) {
            if (reg.address < start || reg.address + reg.size > start + length)
                continue;
            const int at = reg.address - start;
            const std::uint16_t raw = reg.size == 2 ? wordAt(*block, at) : std::uint8_t(block->at(at));
            values.emplace_back(reg.address, reg.decode(raw));
        }
    }
    auto servo = servoBackupFromRegisters(values);
    if (servo && servo->id != id)
        return Error{QCoreApplication::translate("dextra", "servo %1: answers at ID %1 but its id register holds %2").arg(id).arg(servo->id)};
    return servo;
}

Result<ConfigBackup> readConfigBackup(BusController &bus, const std::vector<int> &ids, const QString &port)
{
    if (ids.empty())
        return Error{QCoreApplication::translate("dextra", "no servo to back up: none answered")};
    ConfigBackup backup;
    backup.date = QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
    backup.port = port;
    for (int id : ids) {
        if (Status s = bus.ping(id); !s)
            return Error{QCoreApplication::translate("dextra", "servo %1 does not answer: %2").arg(id).arg(s.errorString())};
        auto servo = readServoBackup(bus, id);
        if (!servo)
            return servo.error();
        backup.servos.push_back(std::move(servo).value());
    }
    return backup;
}

Status checkRestoreOptions(const ConfigBackup &backup, const RestoreOptions &options)
{
    QStringList names = options.only;
    for (const auto &[id, selected] : options.selection) {
        if (!backup.servo(id))
            return Error{QCoreApplication::translate("dextra", "servo %1: not in the backup").arg(id)};
        names += selected;
    }
    for (const QString &name : names) {
        const Register *reg = findRegister(name);
        if (!reg)
            return Error{QCoreApplication::translate("dextra", "register \"%1\": not in the control table").arg(name)};
        if (!reg->writable())
            return Error{QCoreApplication::translate("dextra", "%1 (%2): read-only, it cannot be restored").arg(name).arg(reg->address)};
        if (!isRestorableRegister(*reg))
            return Error{QCoreApplication::translate("dextra", "%1 (%2): not restored; torque, goals and the EEPROM lock are the servo's state, not its configuration")
                             .arg(name).arg(reg->address)};
    }
    for (int id : options.ids)
        if (!backup.servo(id))
            return Error{QCoreApplication::translate("dextra", "servo %1: not in the backup").arg(id)};
    std::set<int> targets;
    for (const ServoBackup &s : backup.servos) {
        if (!restoresServo(options, s.id))
            continue;
        const auto it = options.liveIds.find(s.id);
        const int live = it == options.liveIds.end() ? s.id : it->second;
        if (live < 0 || live > kMaxId)
            return Error{QCoreApplication::translate("dextra", "servo %1: live ID %2 outside 0…%3").arg(s.id).arg(live).arg(kMaxId)};
        if (!targets.insert(live).second)
            return Error{QCoreApplication::translate("dextra", "servo %1: live ID %2 is given to two servos of the backup").arg(s.id).arg(live)};
    }
    for (const auto &[id, live] : options.liveIds)
        if (!backup.servo(id))
            return Error{QCoreApplication::translate("dextra", "servo %1: not in the backup").arg(id)};
    if (baudForIndex(indexForBaud(options.linkBaud)) <= 0)
        return Error{QCoreApplication::translate("dextra", "link baud rate %1: not a Feetech rate").arg(options.linkBaud)};
    return Ok{};
}

QString RestoreReport::summary() const
{
    QStringList done;
    for (const RestoredRegister &r : written)
        done << QStringLiteral("%1 %2→%3 (servo %4)").arg(QLatin1String(r.reg->name)).arg(r.before).arg(r.value).arg(r.liveId);
    QStringList open;
    for (const auto &[id, locked] : eepromLocked)
        if (!locked)
            open << QString::number(id);
    const QString lock = open.isEmpty() ? QCoreApplication::translate("dextra", "EEPROM locked")
                                        : QCoreApplication::translate("dextra", "EEPROM lock NOT confirmed on servo %1").arg(open.join(QStringLiteral(", ")));
    const QString list = done.isEmpty() ? QCoreApplication::translate("dextra", "nothing written") : QCoreApplication::translate("dextra", "written: %1").arg(done.join(QStringLiteral(", ")));
    // No servo touched, no lock to speak of.
    const QString state = eepromLocked.empty() ? list : list + QStringLiteral("; ") + lock;
    if (ok)
        return QCoreApplication::translate("dextra", "Registers restored: %1 (%2 already held their value); %3; link at %4 baud")
            .arg(written.size()).arg(unchanged).arg(state).arg(linkBaud);
    return QCoreApplication::translate("dextra", "Restore stopped: %1; %2; link at %3 baud").arg(error, state).arg(linkBaud);
}

RestoreReport restoreConfigBackup(BusController &bus, const ConfigBackup &backup, const RestoreOptions &options)
{
    RestoreReport report;
    report.linkBaud = options.linkBaud;
    if (Status s = checkRestoreOptions(backup, options); !s) {
        report.error = s.errorString();
        return report;
    }
    const auto selected = [&](int id, const Register &reg) {
        if (!isRestorableRegister(reg))
            return false;
        if (!options.selection.empty())
            return options.selection.count(id) && options.selection.at(id).contains(QLatin1String(reg.name));
        return options.only.isEmpty() || options.only.contains(QLatin1String(reg.name));
    };

    std::vector<ServoPlan> plans;
    int total = 0;
    for (const ServoBackup &s : backup.servos) {
        if (!restoresServo(options, s.id))
            continue;
        const auto it = options.liveIds.find(s.id);
        plans.push_back({&s, it == options.liveIds.end() ? s.id : it->second, {}});
        total += int(std::count_if(controlTable().begin(), controlTable().end(), [&](const Register &r) { return selected(s.id, r); }));
    }
    int done = 0;
    const auto step = [&] {
        ++done;
        if (options.progress)
            options.progress(done, total);
    };
    const auto stop = [&](int lockId, const QString &why) {
        report.error = why;
        report.eepromLocked[lockId] = ensureLocked(bus, lockId);
        return report;
    };

    // Every servo's registers but its ID and baud rate, at the rate and ID it answers at now.
    for (ServoPlan &plan : plans) {
        const ServoBackup &want = *plan.backup;
        auto live = readServoBackup(bus, plan.liveId);
        if (!live) {
            report.error = QCoreApplication::translate("dextra", "servo %1 (the backup's servo %2) at %3 baud: %4")
                               .arg(plan.liveId).arg(want.id).arg(report.linkBaud).arg(live.errorString());
            return report;
        }
        if (live->model != want.model) {
            report.error = QCoreApplication::translate("dextra", "servo %1 is model %2, the backup's servo %3 is model %4; not restored")
                               .arg(plan.liveId).arg(live->model).arg(want.id).arg(want.model);
            return report;
        }
        plan.live = std::move(live).value();
        std::vector<const Register *> differing;
        for (const BackedUpRegister &r : want.registers) {
            if (!selected(want.id, *r.reg) || r.reg->address == RegId || r.reg->address == RegBaudRate)
                continue;
            if (plan.live.value(r.reg->address) != r.value)
                differing.push_back(r.reg);
            else {
                ++report.unchanged;
                step();
            }
        }
        if (!differing.empty()) {
            if (Status s = bus.setTorque(plan.liveId, false); !s)
                return stop(plan.liveId, QCoreApplication::translate("dextra", "servo %1: torque off before the restore failed: %2").arg(plan.liveId).arg(s.errorString()));
        }
        for (const Register *reg : differing) {
            const int value = *want.value(reg->address);
            Status s = bus.writeRegister(plan.liveId, *reg, value);
            if (s && reg->area == Area::Ram) {
                auto back = bus.readRegister(plan.liveId, *reg);
                if (!back)
                    s = back.error();
                else if (*back != value)
                    s = Error{QCoreApplication::translate("dextra", "servo %1: %2 reads back %3 after writing %4").arg(plan.liveId).arg(QLatin1String(reg->name)).arg(*back).arg(value)};
            }
            if (!s)
                return stop(plan.liveId, QCoreApplication::translate("dextra", "servo %1: %2 (%3) = %4 not restored: %5")
                                             .arg(plan.liveId).arg(QLatin1String(reg->name)).arg(reg->address).arg(value).arg(s.errorString()));
            report.written.push_back({want.id, plan.liveId, reg, *plan.live.value(reg->address), value});
            step();
        }
        report.eepromLocked[plan.liveId] = ensureLocked(bus, plan.liveId);
    }

    // ID changes: from now on the servo is addressed by its new ID.
    const Register &idReg = *findRegister(RegId);
    for (ServoPlan &plan : plans) {
        if (!selected(plan.backup->id, idReg))
            continue;
        const int want = plan.backup->id;
        if (plan.liveId != want) {
            if (Status s = bus.changeId(plan.liveId, want); !s) {
                const int at = bus.ping(want) ? want : plan.liveId;
                return stop(at, QCoreApplication::translate("dextra", "servo %1: id (5) = %2 not restored: %3").arg(plan.liveId).arg(want).arg(s.errorString()));
            }
            report.written.push_back({want, plan.liveId, &idReg, plan.liveId, want});
            report.eepromLocked.erase(plan.liveId);
            report.eepromLocked[want] = ensureLocked(bus, want);
            plan.liveId = want;
        } else {
            ++report.unchanged;
        }
        step();
    }

    // Baud changes last, each from the rate every servo answered at; the link follows the last.
    const Register &baudReg = *findRegister(RegBaudRate);
    for (ServoPlan &plan : plans) {
        if (!selected(plan.backup->id, baudReg))
            continue;
        const int want = *plan.backup->value(RegBaudRate);
        const int before = *plan.live.value(RegBaudRate);
        if (want == before) {
            ++report.unchanged;
            step();
            continue;
        }
        if (report.linkBaud != options.linkBaud) {
            if (Status s = bus.transport().setBaud(options.linkBaud); !s)
                return stop(plan.liveId, s.errorString());
            report.linkBaud = options.linkBaud;
        }
        auto switched = bus.changeBaud(plan.liveId, want);
        if (!switched) {
            report.error = QCoreApplication::translate("dextra", "servo %1: baud_rate (6) = %2 not restored: %3").arg(plan.liveId).arg(want).arg(switched.errorString());
            // The servo may be at either rate now: close its lock at whichever it answers.
            for (const int rate : {baudForIndex(want), options.linkBaud}) {
                if (rate <= 0 || !bus.transport().setBaud(rate))
                    continue;
                report.linkBaud = rate;
                if (bus.ping(plan.liveId))
                    break;
            }
            report.eepromLocked[plan.liveId] = ensureLocked(bus, plan.liveId);
            return report;
        }
        if (*switched)
            report.linkBaud = baudForIndex(want);
        report.written.push_back({plan.backup->id, plan.liveId, &baudReg, before, want});
        report.eepromLocked[plan.liveId] = ensureLocked(bus, plan.liveId);
        step();
    }
    report.ok = true;
    return report;
}

} // namespace dextra
