// SPDX-License-Identifier: GPL-3.0-or-later
// LeRobot's calibration file on arbitrary bytes, imported into a design without and one with a
// previous import (homing offsets already set). What is accepted gives motors that validate,
// inside the encoder's range, with the design's ids; the design itself is untouched; and the
// result exports to a file that imports back to the same motors, names and offsets.
#include "require.h"
#include "dextra/interop/lerobot.h"
#include "dextra/interop/motors.h"

#include <QJsonObject>

#include <cstdint>
#include <cstdio>
#include <cstdlib>

using dextra::fuzz::require;
using namespace dextra;
using namespace dextra::interop;

namespace {

DesignDocument importedBefore()
{
    DesignDocument doc;
    doc.motors = handMotors(doc);
    doc.extra.insert(QLatin1String(kLeRobotSection),
                     QJsonObject{{QStringLiteral("1"), QJsonObject{{QStringLiteral("name"), QStringLiteral("a")},
                                                                   {QStringLiteral("homing_offset"), -300}}},
                                 {QStringLiteral("2"), QJsonObject{{QStringLiteral("name"), QStringLiteral("b")},
                                                                   {QStringLiteral("homing_offset"), 1200}}}});
    return doc;
}

/// A motor's LeRobot name and homing offset as an export writes them (defaults filled in).
std::pair<QString, int> effectiveEntry(const DesignDocument &doc, int id, int motorIndex)
{
    const QJsonObject entry = doc.extra.value(QLatin1String(kLeRobotSection)).toObject().value(QString::number(id)).toObject();
    return {entry.value(QLatin1String("name")).toString(defaultLeRobotMotorName(motorIndex)),
            entry.value(QLatin1String("homing_offset")).toInt(0)};
}

void check(const DesignDocument &base, const QByteArray &json)
{
    const Result<DesignDocument> r = importLeRobotCalibration(base, json);
    if (!r) {
        require(!r.errorString().isEmpty(), "refused without a reason");
        return;
    }
    const DesignDocument &out = r.value();
    const std::vector<MotorCalibration> before = handMotors(base);
    require(out.design == base.design && out.notes == base.notes, "the import changed the design");
    require(out.motors.size() == before.size(), "the import added or dropped motors");
    for (std::size_t i = 0; i < out.motors.size(); ++i) {
        const MotorCalibration &m = out.motors[i];
        require(m.id == before[i].id, "the import changed a motor's id");
        require(m.validate().ok(), "the import gave a calibration that does not validate");
        require(0 <= m.minStep && m.minStep <= m.maxStep && m.maxStep <= kLeRobotMaxTick, "a range outside 0…4095");
        require(0 <= m.stepRef && m.stepRef <= kLeRobotMaxTick, "a reference step outside 0…4095");
        require(m.direction == 1 || m.direction == -1, "a direction other than ±1");
    }
    const Result<QByteArray> exported = leRobotCalibration(out);
    require(exported.ok(), "an imported calibration cannot be exported");
    const Result<DesignDocument> again = importLeRobotCalibration(out, exported.value());
    require(again.ok(), "its own export does not import");
    // The export names every motor and writes every offset, so the re-import may add section
    // entries holding the defaults (the default name, offset 0): compare what they mean.
    require(again.value().motors == out.motors && again.value().design == out.design, "export → import changed the motors");
    for (std::size_t i = 0; i < out.motors.size(); ++i)
        require(effectiveEntry(again.value(), out.motors[i].id, int(i)) == effectiveEntry(out, out.motors[i].id, int(i)),
                "export → import changed a motor's name or homing offset");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const DesignDocument fresh;
    static const DesignDocument withOffsets = importedBefore();
    const QByteArray json(reinterpret_cast<const char *>(data), qsizetype(size));
    check(fresh, json);
    check(withOffsets, json);
    return 0;
}
