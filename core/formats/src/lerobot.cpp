// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/formats/lerobot.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <set>

namespace dextra {

namespace {

/// Integer field of one motor entry; the error names motor, field, value and limit.
Result<int> integerField(const QJsonObject &motor, const QString &name, const char *field, int lo, int hi)
{
    const QString key = QLatin1String(field);
    const QJsonValue v = motor.value(key);
    if (v.isUndefined())
        return Error{QCoreApplication::translate("dextra", "%1.%2: missing (an integer in [%3, %4] is required)").arg(name, key).arg(lo).arg(hi)};
    const double d = v.toDouble(std::nan(""));
    if (!v.isDouble() || !std::isfinite(d) || d != std::floor(d))
        return Error{QCoreApplication::translate("dextra", "%1.%2: must be an integer, got %3")
                         .arg(name, key, QString::fromUtf8(QJsonDocument(QJsonArray{v}).toJson(QJsonDocument::Compact))
                                             .mid(1).chopped(1))};
    if (d < lo || d > hi)
        return Error{QCoreApplication::translate("dextra", "%1.%2: %3 is outside [%4, %5]").arg(name, key).arg(d, 0, 'g', 17).arg(lo).arg(hi)};
    return static_cast<int>(d);
}

} // namespace

QByteArray serializeLeRobotCalibration(const std::vector<LeRobotMotor> &motors)
{
    // Written by hand, not through QJsonDocument: draccus writes the fields in declaration
    // order with indent 4, and a reviewer diffing the two files should see no reordering.
    QByteArray out = "{\n";
    for (std::size_t i = 0; i < motors.size(); ++i) {
        const LeRobotMotor &m = motors[i];
        const QByteArray key = QJsonDocument(QJsonArray{m.name}).toJson(QJsonDocument::Compact).mid(1).chopped(1);
        out += "    " + key + ": {\n";
        out += "        \"id\": " + QByteArray::number(m.id) + ",\n";
        out += "        \"drive_mode\": " + QByteArray::number(m.driveMode) + ",\n";
        out += "        \"homing_offset\": " + QByteArray::number(m.homingOffset) + ",\n";
        out += "        \"range_min\": " + QByteArray::number(m.rangeMin) + ",\n";
        out += "        \"range_max\": " + QByteArray::number(m.rangeMax) + "\n";
        out += i + 1 < motors.size() ? "    },\n" : "    }\n";
    }
    out += "}\n";
    return out;
}

Result<std::vector<LeRobotMotor>> parseLeRobotCalibration(const QByteArray &json)
{
    QJsonParseError parseError;
    const QJsonDocument parsed = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError)
        return Error{QCoreApplication::translate("dextra", "not valid JSON at byte %1: %2").arg(parseError.offset).arg(parseError.errorString())};
    if (!parsed.isObject())
        return Error{QCoreApplication::translate("dextra", "a LeRobot calibration must be one JSON object keyed by motor name")};
    const QJsonObject file = parsed.object();
    if (file.isEmpty())
        return Error{QCoreApplication::translate("dextra", "the LeRobot calibration names no motor")};
    std::vector<LeRobotMotor> motors;
    std::set<int> seen;
    for (auto it = file.begin(); it != file.end(); ++it) {
        const QString name = it.key();
        if (!it.value().isObject())
            return Error{QCoreApplication::translate("dextra", "%1: must be an object {id, drive_mode, homing_offset, range_min, range_max}").arg(name)};
        const QJsonObject m = it.value().toObject();
        Result<int> id = integerField(m, name, "id", 0, 253);
        if (!id)
            return id.error();
        Result<int> driveMode = integerField(m, name, "drive_mode", 0, 1);
        if (!driveMode)
            return driveMode.error();
        Result<int> offset = integerField(m, name, "homing_offset", -kLeRobotMaxHomingOffset, kLeRobotMaxHomingOffset);
        if (!offset)
            return offset.error();
        Result<int> rangeMin = integerField(m, name, "range_min", 0, kLeRobotMaxTick);
        if (!rangeMin)
            return rangeMin.error();
        Result<int> rangeMax = integerField(m, name, "range_max", 0, kLeRobotMaxTick);
        if (!rangeMax)
            return rangeMax.error();
        if (rangeMin.value() > rangeMax.value())
            return Error{QCoreApplication::translate("dextra", "%1.range_min: %2 is above range_max %3: the travel crosses the encoder's 0/4095 wrap "
                            "(re-home the servo so the travel lies inside 0…4095)")
                             .arg(name).arg(rangeMin.value()).arg(rangeMax.value())};
        if (!seen.insert(id.value()).second)
            return Error{QCoreApplication::translate("dextra", "%1.id: %2 is used by two motors").arg(name).arg(id.value())};
        motors.push_back({name, *id, *driveMode, *offset, *rangeMin, *rangeMax});
    }
    return motors;
}

} // namespace dextra
