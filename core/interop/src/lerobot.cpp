// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/interop/lerobot.h"
#include "dextra/interop/motors.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace dextra::interop {

namespace {

QJsonObject sectionEntry(const DesignDocument &doc, int id)
{
    return doc.extra.value(QLatin1String(kLeRobotSection)).toObject().value(QString::number(id)).toObject();
}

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

QString defaultLeRobotMotorName(int motorIndex)
{
    // Motor 1 drives the index and middle fingers, motor 2 the ring, little finger and thumb.
    return motorIndex == 0 ? QStringLiteral("index_middle")
         : motorIndex == 1 ? QStringLiteral("ring_little_thumb")
                           : QStringLiteral("motor_%1").arg(motorIndex + 1);
}

Result<QByteArray> leRobotCalibration(const DesignDocument &doc)
{
    const std::vector<MotorCalibration> motors = handMotors(doc);
    // Written by hand, not through QJsonDocument: draccus writes the fields in declaration
    // order with indent 4, and a reviewer diffing the two files should see no reordering.
    QByteArray out = "{\n";
    std::set<QString> names;
    for (std::size_t i = 0; i < motors.size(); ++i) {
        const MotorCalibration &c = motors[i];
        if (Status s = c.validate(); !s)
            return Error{s.errorString()};
        const QJsonObject entry = sectionEntry(doc, c.id);
        const QString name = entry.value(QLatin1String("name")).toString(defaultLeRobotMotorName(int(i)));
        if (!names.insert(name).second)
            return Error{QCoreApplication::translate("dextra", "lerobot: motor name \"%1\" is used twice").arg(name)};
        const int offset = entry.value(QLatin1String("homing_offset")).toInt(0);
        if (std::abs(offset) > kLeRobotMaxHomingOffset)
            return Error{QCoreApplication::translate("dextra", "lerobot.%1.homing_offset: %2 is outside [-%3, %3]").arg(c.id).arg(offset).arg(kLeRobotMaxHomingOffset)};
        const QByteArray key = QJsonDocument(QJsonArray{name}).toJson(QJsonDocument::Compact).mid(1).chopped(1);
        out += "    " + key + ": {\n";
        out += "        \"id\": " + QByteArray::number(c.id) + ",\n";
        out += "        \"drive_mode\": " + QByteArray(c.direction == 1 ? "0" : "1") + ",\n";
        out += "        \"homing_offset\": " + QByteArray::number(offset) + ",\n";
        out += "        \"range_min\": " + QByteArray::number(c.minStep) + ",\n";
        out += "        \"range_max\": " + QByteArray::number(c.maxStep) + "\n";
        out += i + 1 < motors.size() ? "    },\n" : "    }\n";
    }
    out += "}\n";
    return out;
}

Result<DesignDocument> importLeRobotCalibration(const DesignDocument &doc, const QByteArray &json)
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

    DesignDocument out = doc;
    out.motors = handMotors(doc);
    QJsonObject section = doc.extra.value(QLatin1String(kLeRobotSection)).toObject();
    QStringList knownIds;
    for (const MotorCalibration &c : out.motors)
        knownIds << QString::number(c.id);
    std::set<int> seen;
    for (auto it = file.begin(); it != file.end(); ++it) {
        const QString name = it.key();
        if (!it.value().isObject())
            return Error{QCoreApplication::translate("dextra", "%1: must be an object {id, drive_mode, homing_offset, range_min, range_max}").arg(name)};
        const QJsonObject m = it.value().toObject();
        Result<int> id = integerField(m, name, "id", 0, 253);
        if (!id)
            return Error{id.errorString()};
        Result<int> driveMode = integerField(m, name, "drive_mode", 0, 1);
        if (!driveMode)
            return Error{driveMode.errorString()};
        Result<int> offset = integerField(m, name, "homing_offset", -kLeRobotMaxHomingOffset, kLeRobotMaxHomingOffset);
        if (!offset)
            return Error{offset.errorString()};
        Result<int> rangeMin = integerField(m, name, "range_min", 0, kLeRobotMaxTick);
        if (!rangeMin)
            return Error{rangeMin.errorString()};
        Result<int> rangeMax = integerField(m, name, "range_max", 0, kLeRobotMaxTick);
        if (!rangeMax)
            return Error{rangeMax.errorString()};
        if (rangeMin.value() > rangeMax.value())
            return Error{QCoreApplication::translate("dextra", "%1.range_min: %2 is above range_max %3: the travel crosses the encoder's 0/4095 wrap "
                            "(re-home the servo so the travel lies inside 0…4095)")
                             .arg(name).arg(rangeMin.value()).arg(rangeMax.value())};
        if (!seen.insert(id.value()).second)
            return Error{QCoreApplication::translate("dextra", "%1.id: %2 is used by two motors").arg(name).arg(id.value())};
        auto motor = std::find_if(out.motors.begin(), out.motors.end(),
                                  [&](const MotorCalibration &c) { return c.id == id.value(); });
        if (motor == out.motors.end())
            return Error{QCoreApplication::translate("dextra", "%1.id: %2 matches no motor of the design (ids %3)")
                             .arg(name).arg(id.value()).arg(knownIds.join(QStringLiteral(", ")))};

        const QString idKey = QString::number(id.value());
        const int oldOffset = section.value(idKey).toObject().value(QLatin1String("homing_offset")).toInt(0);
        // Present = Actual − Offset: the same pose reads (old − new) steps more after the change.
        const int stepRef = motor->stepRef + oldOffset - offset.value();
        if (stepRef < 0 || stepRef > kLeRobotMaxTick)
            return Error{QCoreApplication::translate("dextra", "%1.homing_offset: %2 moves the reference step %3 to %4, outside [0, %5] "
                            "(across the encoder wrap)")
                             .arg(name).arg(offset.value()).arg(motor->stepRef).arg(stepRef).arg(kLeRobotMaxTick)};
        motor->stepRef = stepRef;
        motor->direction = driveMode.value() == 0 ? 1 : -1;
        motor->minStep = rangeMin.value();
        motor->maxStep = rangeMax.value();
        section.insert(idKey, QJsonObject{{QStringLiteral("name"), name},
                                          {QStringLiteral("homing_offset"), offset.value()}});
    }
    // A motor the file does not name keeps its name (or the default one): a file that gives
    // that name to another motor would leave two motors of one name, which no export can write.
    std::map<QString, int> nameOwner;
    for (std::size_t i = 0; i < out.motors.size(); ++i) {
        const int id = out.motors[i].id;
        const QString name = section.value(QString::number(id)).toObject().value(QLatin1String("name"))
                                 .toString(defaultLeRobotMotorName(int(i)));
        const auto [owner, fresh] = nameOwner.emplace(name, id);
        if (!fresh) {
            const int named = file.value(name).toObject().value(QLatin1String("id")).toInt(); // validated above
            const int kept = named == id ? owner->second : id;
            return Error{QCoreApplication::translate("dextra", "%1.id: %2 takes the name of motor %3, which the file does not name "
                                                               "(LeRobot names each motor once)")
                             .arg(name).arg(named).arg(kept)};
        }
    }
    out.extra.insert(QLatin1String(kLeRobotSection), section);
    return out;
}

} // namespace dextra::interop
