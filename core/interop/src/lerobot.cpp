// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/interop/lerobot.h"
#include "dextra/interop/motors.h"

#include "dextra/formats/lerobot.h"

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
    std::vector<LeRobotMotor> out;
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
        out.push_back({name, c.id, c.direction == 1 ? 0 : 1, offset, c.minStep, c.maxStep});
    }
    return serializeLeRobotCalibration(out);
}

Result<DesignDocument> importLeRobotCalibration(const DesignDocument &doc, const QByteArray &json)
{
    auto parsed = parseLeRobotCalibration(json);
    if (!parsed)
        return parsed.error();

    DesignDocument out = doc;
    out.motors = handMotors(doc);
    QJsonObject section = doc.extra.value(QLatin1String(kLeRobotSection)).toObject();
    QStringList knownIds;
    for (const MotorCalibration &c : out.motors)
        knownIds << QString::number(c.id);
    std::map<QString, int> fileIds; // the file's motor names and their ids
    for (const LeRobotMotor &m : parsed.value()) {
        fileIds[m.name] = m.id;
        auto motor = std::find_if(out.motors.begin(), out.motors.end(), [&](const MotorCalibration &c) { return c.id == m.id; });
        if (motor == out.motors.end())
            return Error{QCoreApplication::translate("dextra", "%1.id: %2 matches no motor of the design (ids %3)")
                             .arg(m.name).arg(m.id).arg(knownIds.join(QStringLiteral(", ")))};

        const QString idKey = QString::number(m.id);
        const int oldOffset = section.value(idKey).toObject().value(QLatin1String("homing_offset")).toInt(0);
        // Present = Actual − Offset: the same pose reads (old − new) steps more after the change.
        const int stepRef = motor->stepRef + oldOffset - m.homingOffset;
        if (stepRef < 0 || stepRef > kLeRobotMaxTick)
            return Error{QCoreApplication::translate("dextra", "%1.homing_offset: %2 moves the reference step %3 to %4, outside [0, %5] "
                            "(across the encoder wrap)")
                             .arg(m.name).arg(m.homingOffset).arg(motor->stepRef).arg(stepRef).arg(kLeRobotMaxTick)};
        motor->stepRef = stepRef;
        motor->direction = m.driveMode == 0 ? 1 : -1;
        motor->minStep = m.rangeMin;
        motor->maxStep = m.rangeMax;
        section.insert(idKey, QJsonObject{{QStringLiteral("name"), m.name}, {QStringLiteral("homing_offset"), m.homingOffset}});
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
            const auto inFile = fileIds.find(name);
            const int named = inFile == fileIds.end() ? 0 : inFile->second;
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
