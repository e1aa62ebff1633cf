// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/bus/configbackup.h"

#include "dextra/bus/stsprotocol.h"
#include "dextra/formats/file.h"
#include "dextra/formats/json.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace dextra {

using namespace dextra::sts;

namespace {

Error missing(const QString &field)
{
    return Error{QCoreApplication::translate("dextra", "%1: missing").arg(field)};
}

Error outside(const QString &field, const QString &value, qint64 lo, qint64 hi)
{
    return Error{QCoreApplication::translate("dextra", "%1: %2 outside %3…%4").arg(field, value).arg(lo).arg(hi)};
}

Error expected(const QString &field, const QString &want, const QString &got)
{
    return Error{QCoreApplication::translate("dextra", "%1: expected %2, got %3").arg(field, want, got)};
}

/// An integer field inside [lo, hi].
Result<int> integer(const QJsonObject &o, const char *key, const QString &field, qint64 lo, qint64 hi)
{
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined())
        return missing(field);
    const double d = v.toDouble(std::numeric_limits<double>::quiet_NaN());
    if (!v.isDouble() || !std::isfinite(d) || d != std::floor(d))
        return expected(field, QCoreApplication::translate("dextra", "an integer"), json::shown(v));
    if (d < double(lo) || d > double(hi))
        return outside(field, json::shown(v), lo, hi);
    return int(d);
}

/// The smallest and largest decoded value a register's bytes can hold.
std::pair<int, int> encodableRange(const Register &reg)
{
    if (reg.signBit >= 0) {
        const int magnitude = (1 << reg.signBit) - 1;
        return {-magnitude, magnitude};
    }
    return {0, reg.size == 1 ? 0xFF : 0xFFFF};
}

QString firmwareText(int major, int minor)
{
    return QStringLiteral("%1.%2").arg(major).arg(minor);
}

Result<ServoBackup> parseServo(const QJsonValue &value, const QString &at)
{
    if (!value.isObject())
        return expected(at, QCoreApplication::translate("dextra", "an object"), json::shown(value));
    const QJsonObject o = value.toObject();
    auto id = integer(o, "id", at + QStringLiteral(".id"), 0, kMaxId);
    if (!id)
        return id.error();
    auto model = integer(o, "model", at + QStringLiteral(".model"), 0, 0xFFFF);
    if (!model)
        return model.error();
    const QJsonValue firmware = o.value(QLatin1String("firmware"));
    if (firmware.isUndefined())
        return missing(at + QStringLiteral(".firmware"));
    const QStringList parts = firmware.toString().split(QLatin1Char('.'));
    bool majorOk = false, minorOk = false;
    const int major = parts.size() == 2 ? parts[0].toInt(&majorOk) : -1;
    const int minor = parts.size() == 2 ? parts[1].toInt(&minorOk) : -1;
    if (!firmware.isString() || !majorOk || !minorOk || major < 0 || major > 255 || minor < 0 || minor > 255
        || firmware.toString() != firmwareText(major, minor))
        return expected(at + QStringLiteral(".firmware"), QCoreApplication::translate("dextra", "\"MAJOR.MINOR\" with each 0…255"), json::shown(firmware));

    const QJsonValue registers = o.value(QLatin1String("registers"));
    if (registers.isUndefined())
        return missing(at + QStringLiteral(".registers"));
    if (!registers.isArray())
        return expected(at + QStringLiteral(".registers"), QCoreApplication::translate("dextra", "an array"), json::shown(registers));
    std::map<int, int> values;
    const QJsonArray list = registers.toArray();
    for (qsizetype i = 0; i < list.size(); ++i) {
        const QString field = QStringLiteral("%1.registers[%2]").arg(at).arg(i);
        if (!list[i].isObject())
            return expected(field, QCoreApplication::translate("dextra", "an object"), json::shown(list[i]));
        const QJsonObject r = list[i].toObject();
        auto address = integer(r, "address", field + QStringLiteral(".address"), 0, kTableSize - 1);
        if (!address)
            return address.error();
        const Register *reg = findRegister(*address);
        if (!reg)
            return Error{QCoreApplication::translate("dextra", "%1.address: %2 is no register of the control table").arg(field).arg(*address)};
        const QJsonValue name = r.value(QLatin1String("name"));
        if (name.isUndefined())
            return missing(field + QStringLiteral(".name"));
        if (name.toString() != QLatin1String(reg->name) || !name.isString())
            return expected(field + QStringLiteral(".name"), QStringLiteral("\"%1\"").arg(QLatin1String(reg->name)), json::shown(name));
        const auto [lo, hi] = encodableRange(*reg);
        auto v = integer(r, "value", QStringLiteral("%1.value (%2)").arg(field, QLatin1String(reg->name)), lo, hi);
        if (!v)
            return v.error();
        if (!values.emplace(*address, *v).second)
            return Error{QCoreApplication::translate("dextra", "%1: %2 (%3) appears twice").arg(field, QLatin1String(reg->name)).arg(*address)};
    }
    std::vector<std::pair<int, int>> flat(values.begin(), values.end());
    auto servo = servoBackupFromRegisters(flat);
    if (!servo)
        return Error{at + QStringLiteral(".registers: ") + servo.errorString()};
    // The header fields repeat registers for people reading the file: they must agree.
    if (servo->id != *id)
        return expected(at + QStringLiteral(".id"), QCoreApplication::translate("dextra", "%1 (register id)").arg(servo->id), QString::number(*id));
    if (servo->model != *model)
        return expected(at + QStringLiteral(".model"), QCoreApplication::translate("dextra", "%1 (registers model_low, model_high)").arg(servo->model),
                        QString::number(*model));
    if (servo->firmwareMajor != major || servo->firmwareMinor != minor)
        return expected(at + QStringLiteral(".firmware"),
                        QCoreApplication::translate("dextra", "%1 (registers firmware_major, firmware_minor)").arg(firmwareText(servo->firmwareMajor, servo->firmwareMinor)),
                        json::shown(firmware));
    return servo;
}

} // namespace

std::optional<int> ServoBackup::value(int address) const
{
    for (const BackedUpRegister &r : registers)
        if (r.reg->address == address)
            return r.value;
    return std::nullopt;
}

const ServoBackup *ConfigBackup::servo(int id) const
{
    const auto it = std::find_if(servos.begin(), servos.end(), [id](const ServoBackup &s) { return s.id == id; });
    return it == servos.end() ? nullptr : &*it;
}

Result<ServoBackup> servoBackupFromRegisters(const std::vector<std::pair<int, int>> &addressValues)
{
    ServoBackup s;
    for (const Register &reg : controlTable()) {
        const auto it = std::find_if(addressValues.begin(), addressValues.end(),
                                     [&](const auto &av) { return av.first == reg.address; });
        if (it == addressValues.end())
            return Error{QCoreApplication::translate("dextra", "%1 (%2): missing").arg(QLatin1String(reg.name)).arg(reg.address)};
        s.registers.push_back({&reg, it->second});
    }
    s.id = *s.value(RegId);
    s.model = *s.value(RegModelLow) | (*s.value(RegModelHigh) << 8);
    s.firmwareMajor = *s.value(RegFirmwareMajor);
    s.firmwareMinor = *s.value(RegFirmwareMinor);
    return s;
}

QByteArray serializeConfigBackup(const ConfigBackup &backup)
{
    QJsonArray servos;
    for (const ServoBackup &s : backup.servos) {
        QJsonArray registers;
        for (const BackedUpRegister &r : s.registers)
            registers.append(QJsonObject{{QStringLiteral("address"), r.reg->address},
                                         {QStringLiteral("name"), QLatin1String(r.reg->name)},
                                         {QStringLiteral("value"), r.value}});
        servos.append(QJsonObject{{QStringLiteral("id"), s.id},
                                  {QStringLiteral("model"), s.model},
                                  {QStringLiteral("firmware"), firmwareText(s.firmwareMajor, s.firmwareMinor)},
                                  {QStringLiteral("registers"), registers}});
    }
    const QJsonObject root{{QStringLiteral("format"), QLatin1String(kConfigBackupFormatName)},
                           {QStringLiteral("version"), kConfigBackupFormatVersion},
                           {QStringLiteral("date"), backup.date},
                           {QStringLiteral("port"), backup.port},
                           {QStringLiteral("servos"), servos}};
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

Result<ConfigBackup> parseConfigBackup(const QByteArray &json)
{
    QJsonParseError err;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &err);
    if (err.error != QJsonParseError::NoError)
        return Error{QCoreApplication::translate("dextra", "not JSON: %1 at byte %2").arg(err.errorString()).arg(err.offset)};
    if (!doc.isObject())
        return expected(QStringLiteral("document"), QCoreApplication::translate("dextra", "an object"), doc.isArray() ? QStringLiteral("an array") : QStringLiteral("a value"));
    const QJsonObject root = doc.object();
    const QJsonValue format = root.value(QLatin1String("format"));
    if (format.isUndefined())
        return missing(QStringLiteral("format"));
    if (format.toString() != QLatin1String(kConfigBackupFormatName) || !format.isString())
        return expected(QStringLiteral("format"), QStringLiteral("\"%1\"").arg(QLatin1String(kConfigBackupFormatName)), json::shown(format));
    auto version = integer(root, "version", QStringLiteral("version"), 1, 1000000);
    if (!version)
        return version.error();
    if (*version != kConfigBackupFormatVersion)
        return Error{QCoreApplication::translate("dextra", "version: %1, this program reads version %2").arg(*version).arg(kConfigBackupFormatVersion)};

    ConfigBackup backup;
    const QJsonValue date = root.value(QLatin1String("date"));
    if (date.isUndefined())
        return missing(QStringLiteral("date"));
    const QDateTime when = QDateTime::fromString(date.toString(), Qt::ISODate);
    if (!date.isString() || !when.isValid() || when.timeSpec() != Qt::UTC || !date.toString().endsWith(QLatin1Char('Z')))
        return expected(QStringLiteral("date"), QCoreApplication::translate("dextra", "a UTC date \"YYYY-MM-DDThh:mm:ssZ\""), json::shown(date));
    backup.date = date.toString();
    const QJsonValue port = root.value(QLatin1String("port"));
    if (!port.isUndefined() && !port.isString())
        return expected(QStringLiteral("port"), QCoreApplication::translate("dextra", "a string"), json::shown(port));
    backup.port = port.toString();

    const QJsonValue servos = root.value(QLatin1String("servos"));
    if (servos.isUndefined())
        return missing(QStringLiteral("servos"));
    if (!servos.isArray())
        return expected(QStringLiteral("servos"), QCoreApplication::translate("dextra", "an array"), json::shown(servos));
    const QJsonArray list = servos.toArray();
    if (list.isEmpty())
        return Error{QCoreApplication::translate("dextra", "servos: empty, a backup holds at least one servo")};
    std::set<int> ids;
    for (qsizetype i = 0; i < list.size(); ++i) {
        const QString at = QStringLiteral("servos[%1]").arg(i);
        auto servo = parseServo(list[i], at);
        if (!servo)
            return servo.error();
        if (!ids.insert(servo->id).second)
            return Error{QCoreApplication::translate("dextra", "%1.id: %2 appears twice").arg(at).arg(servo->id)};
        backup.servos.push_back(std::move(servo).value());
    }
    return backup;
}

Status saveConfigBackup(const ConfigBackup &backup, const QString &path)
{
    return writeFileAtomically(path, serializeConfigBackup(backup));
}

Result<ConfigBackup> loadConfigBackup(const QString &path)
{
    // A backup of every servo a bus can hold is a few hundred kB: more is not a backup.
    const Result<QByteArray> bytes =
        readFileLimited(path, qint64(4) << 20, QCoreApplication::translate("dextra", "a servo backup"));
    if (!bytes)
        return bytes.error();
    auto backup = parseConfigBackup(*bytes);
    if (!backup)
        return Error{QStringLiteral("%1: %2").arg(path, backup.errorString())};
    return backup;
}

bool isConfigurationRegister(const Register &reg)
{
    return reg.area == Area::Eeprom || reg.writable();
}

bool isRestorableRegister(const Register &reg)
{
    return reg.writable() && reg.address != RegTorqueEnable && reg.address != RegGoalPosition && reg.address != RegLock;
}

std::vector<RegisterDifference> diffConfigBackups(const ConfigBackup &left, const ConfigBackup &right)
{
    std::set<int> ids;
    for (const ServoBackup &s : left.servos)
        ids.insert(s.id);
    for (const ServoBackup &s : right.servos)
        ids.insert(s.id);
    std::vector<RegisterDifference> out;
    for (int id : ids) {
        const ServoBackup *a = left.servo(id);
        const ServoBackup *b = right.servo(id);
        for (const Register &reg : controlTable()) {
            if (!isConfigurationRegister(reg))
                continue;
            RegisterDifference d{id, &reg, a ? a->value(reg.address) : std::nullopt, b ? b->value(reg.address) : std::nullopt};
            if (d.left != d.right)
                out.push_back(d);
        }
    }
    return out;
}

} // namespace dextra
