// SPDX-License-Identifier: GPL-3.0-or-later
// The configuration-backup subcommands of dextra-cli: backup, restore, diff.
#include "cli.h"
#include "json.h"
#include "options.h"

#include "dextra/bus/buscontroller.h"
#include "dextra/bus/configbackup.h"
#include "dextra/bus/configrestore.h"
#include "dextra/bus/transport.h"

#include <QJsonArray>

#include <map>

namespace dextra::cli {

namespace {

const QString kIds = QStringLiteral("ids");

/// "1,2" → IDs; nullopt after printing a usage error naming the option and the value.
std::optional<std::vector<int>> idList(const QCommandLineParser &p, const QString &option)
{
    std::vector<int> ids;
    const QString text = p.value(option);
    for (const QString &part : text.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        bool ok = false;
        const int id = part.trimmed().toInt(&ok);
        if (!ok || id < 0 || id > sts::kMaxId) {
            fail(ExitUsage, QStringLiteral("--%1: '%2' is not an ID in 0…%3").arg(option, part).arg(sts::kMaxId));
            return std::nullopt;
        }
        ids.push_back(id);
    }
    if (ids.empty()) {
        fail(ExitUsage, QStringLiteral("--%1: no ID given").arg(option));
        return std::nullopt;
    }
    return ids;
}

/// --ids, or every servo a scan of 0…253 finds.
std::optional<std::vector<int>> servoIds(const QCommandLineParser &p, HandSession &s)
{
    if (p.isSet(kIds))
        return idList(p, kIds);
    std::vector<int> ids;
    for (const ServoInfo &info : s.bus().scan(0, sts::kMaxId, 0.003))
        ids.push_back(info.id);
    return ids;
}

QJsonObject servoSummary(const ServoBackup &s)
{
    return {{QStringLiteral("id"), s.id},
            {QStringLiteral("model"), s.model},
            {QStringLiteral("firmware"), QStringLiteral("%1.%2").arg(s.firmwareMajor).arg(s.firmwareMinor)},
            {QStringLiteral("registers"), int(s.registers.size())}};
}

QJsonValue valueOrNull(const std::optional<int> &v)
{
    return v ? QJsonValue(*v) : QJsonValue(QJsonValue::Null);
}

int runBackup(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral("Save every register of every servo (EEPROM and RAM) to a backup file."));
    addHandPortOptions(p);
    p.addOption({QStringLiteral("out"), QStringLiteral("The backup file to write (JSON, format dextra-servo-backup)."), QStringLiteral("FILE")});
    p.addOption({kIds, QStringLiteral("Servo IDs to back up (default: every servo a scan finds)."), QStringLiteral("ID,…")});
    if (auto exit = parseOrExit(p, args, {}))
        return *exit;
    if (!p.isSet(QStringLiteral("out")))
        return fail(ExitUsage, QStringLiteral("--out is required (the backup file to write)"));
    HandSession s;
    if (auto exit = openHandSession(p, s))
        return *exit;
    auto ids = servoIds(p, s);
    if (!ids)
        return ExitUsage;
    if (s.bus().linkLost())
        return fail(ExitInvalid, QStringLiteral("%1: the link failed during the scan").arg(s.port));
    auto backup = readConfigBackup(s.bus(), *ids, s.port);
    if (!backup)
        return fail(ExitInvalid, backup.errorString());
    const QString out = p.value(QStringLiteral("out"));
    if (Status st = saveConfigBackup(*backup, out); !st)
        return fail(ExitInvalid, st.errorString());
    QJsonArray servos;
    for (const ServoBackup &servo : backup->servos)
        servos.append(servoSummary(servo));
    printJson({{QStringLiteral("out"), out},
               {QStringLiteral("port"), s.port},
               {QStringLiteral("date"), backup->date},
               {QStringLiteral("servos"), servos},
               {QStringLiteral("bus"), busCountersJson(s.bus().counters())}});
    return ExitOk;
}

int runRestore(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Restore registers from a backup: per servo unlock, write, lock, read back; ID and baud changes last."));
    addHandPortOptions(p);
    p.addOption({QStringLiteral("only"), QStringLiteral("Only these registers (names as in the control table)."), QStringLiteral("REG,…")});
    p.addOption({kIds, QStringLiteral("Only these servos of the backup."), QStringLiteral("ID,…")});
    p.addOption({QStringLiteral("map"),
                 QStringLiteral("Restore the backup's servo B onto the servo answering at ID L now (e.g. after a renumbering)."),
                 QStringLiteral("B=L,…")});
    if (auto exit = parseOrExit(p, args, QStringLiteral("BACKUP")))
        return *exit;
    if (p.positionalArguments().size() != 1)
        return fail(ExitUsage, QStringLiteral("restore takes one backup file (see 'dextra-cli restore --help')"));
    auto backup = loadConfigBackup(p.positionalArguments().first());
    if (!backup)
        return fail(ExitInvalid, backup.errorString());

    RestoreOptions options;
    if (p.isSet(QStringLiteral("only")))
        options.only = p.value(QStringLiteral("only")).split(QLatin1Char(','), Qt::SkipEmptyParts);
    if (p.isSet(kIds)) {
        auto ids = idList(p, kIds);
        if (!ids)
            return ExitUsage;
        options.ids = *ids;
    }
    for (const QString &pair : p.value(QStringLiteral("map")).split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        const QStringList parts = pair.split(QLatin1Char('='));
        bool okB = false, okL = false;
        const int b = parts.size() == 2 ? parts[0].trimmed().toInt(&okB) : -1;
        const int l = parts.size() == 2 ? parts[1].trimmed().toInt(&okL) : -1;
        if (!okB || !okL)
            return fail(ExitUsage, QStringLiteral("--map: '%1' is not BACKUP_ID=LIVE_ID").arg(pair));
        options.liveIds[b] = l;
    }
    HandSession s;
    options.linkBaud = s.baud;
    if (p.isSet(QStringLiteral("baud")))
        options.linkBaud = p.value(QStringLiteral("baud")).toInt();
    if (Status st = checkRestoreOptions(*backup, options); !st)
        return fail(ExitUsage, st.errorString());
    if (auto exit = openHandSession(p, s))
        return *exit;
    options.linkBaud = s.baud;

    const RestoreReport report = restoreConfigBackup(s.bus(), *backup, options);
    // A moved calibration (an offset or ID restored) goes into the design file, as in the GUI.
    QJsonArray carried;
    const std::vector<CalibrationCarried> moved = s.bus().takeCarriedCalibrations();
    for (const CalibrationCarried &c : moved) {
        carried.append(c.text);
        if (s.doc)
            for (MotorCalibration &m : s.doc->motors)
                if (m.id == c.previousId)
                    m = c.calibration;
    }
    if (s.doc && !moved.empty())
        if (Status st = saveDesignDocument(*s.doc, p.value(QStringLiteral("design"))); !st)
            return fail(ExitInvalid, QStringLiteral("%1; the design file could not follow: %2").arg(report.summary(), st.errorString()));
    if (!report.ok)
        return fail(ExitInvalid, report.summary());

    QJsonArray written;
    for (const RestoredRegister &r : report.written)
        written.append(QJsonObject{{QStringLiteral("id"), r.backupId},
                                   {QStringLiteral("live_id"), r.liveId},
                                   {QStringLiteral("register"), QLatin1String(r.reg->name)},
                                   {QStringLiteral("address"), r.reg->address},
                                   {QStringLiteral("from"), r.before},
                                   {QStringLiteral("to"), r.value}});
    QJsonObject locked;
    for (const auto &[id, closed] : report.eepromLocked)
        locked.insert(QString::number(id), closed);
    printJson({{QStringLiteral("port"), s.port},
               {QStringLiteral("backup"), p.positionalArguments().first()},
               {QStringLiteral("written"), written},
               {QStringLiteral("unchanged"), report.unchanged},
               {QStringLiteral("link_baud"), report.linkBaud},
               {QStringLiteral("eeprom_locked"), locked},
               {QStringLiteral("calibrations_carried"), carried},
               {QStringLiteral("bus"), busCountersJson(s.bus().counters())}});
    return ExitOk;
}

int runDiff(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "The configuration registers that differ between two backups, or (with --port) between a backup and the live servos."));
    addHandPortOptions(p);
    if (auto exit = parseOrExit(p, args, QStringLiteral("A [B]")))
        return *exit;
    const QStringList files = p.positionalArguments();
    const bool live = p.isSet(QStringLiteral("port"));
    if (files.size() != (live ? 1 : 2))
        return fail(ExitUsage, live ? QStringLiteral("diff --port takes one backup file to compare with the live servos")
                                    : QStringLiteral("diff takes two backup files (or one and --port)"));
    auto left = loadConfigBackup(files[0]);
    if (!left)
        return fail(ExitInvalid, left.errorString());
    std::optional<ConfigBackup> right;
    QString rightName;
    QJsonObject bus;
    if (live) {
        HandSession s;
        if (auto exit = openHandSession(p, s))
            return *exit;
        std::vector<int> ids;
        for (const ServoBackup &servo : left->servos)
            ids.push_back(servo.id);
        auto now = readConfigBackup(s.bus(), ids, s.port);
        if (!now)
            return fail(ExitInvalid, now.errorString());
        right = *now;
        rightName = QStringLiteral("live:%1").arg(s.port);
        bus = busCountersJson(s.bus().counters());
    } else {
        auto b = loadConfigBackup(files[1]);
        if (!b)
            return fail(ExitInvalid, b.errorString());
        right = *b;
        rightName = files[1];
    }
    QJsonArray differences;
    for (const RegisterDifference &d : diffConfigBackups(*left, *right))
        differences.append(QJsonObject{{QStringLiteral("id"), d.id},
                                       {QStringLiteral("register"), QLatin1String(d.reg->name)},
                                       {QStringLiteral("address"), d.reg->address},
                                       {QStringLiteral("area"), d.reg->area == sts::Area::Eeprom ? QStringLiteral("eeprom") : QStringLiteral("ram")},
                                       {QStringLiteral("left"), valueOrNull(d.left)},
                                       {QStringLiteral("right"), valueOrNull(d.right)}});
    QJsonObject out{{QStringLiteral("left"), files[0]},
                    {QStringLiteral("right"), rightName},
                    {QStringLiteral("identical"), differences.isEmpty()},
                    {QStringLiteral("differences"), differences}};
    if (live)
        out.insert(QStringLiteral("bus"), bus);
    printJson(out);
    return ExitOk;
}

} // namespace

std::vector<Command> backupCommands()
{
    return {
        {QStringLiteral("backup"), QStringLiteral("Save every servo's registers to a backup file"), runBackup},
        {QStringLiteral("restore"), QStringLiteral("Restore registers from a backup (unlock, write, lock, read back)"), runRestore},
        {QStringLiteral("diff"), QStringLiteral("Registers that differ between two backups, or a backup and the live servos"), runDiff},
    };
}

} // namespace dextra::cli
