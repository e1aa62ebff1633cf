// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/design/designfile.h"
#include "dextra/design/servolibrary.h"
#include "dextra/formats/file.h"
#include "dextra/formats/json.h"

#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>
#include <QSaveFile>
#include <QSet>

#include <cmath>

namespace dextra {

namespace {

using json::FieldReader;
using json::typeName;

// Keys this version reads and writes; anything else is kept in DesignDocument::extra.
const QStringList &knownKeys()
{
    static const QStringList keys{
        QStringLiteral("format"), QStringLiteral("version"), QStringLiteral("R_A"), QStringLiteral("R_B"),
        QStringLiteral("H"), QStringLiteral("L"), QStringLiteral("target_pull"), QStringLiteral("theta_min"),
        QStringLiteral("theta_max"), QStringLiteral("gamma"), QStringLiteral("candidates"), QStringLiteral("solver"),
        QStringLiteral("step"), QStringLiteral("max_stroke"), QStringLiteral("min_clearance"), QStringLiteral("motors"),
        QStringLiteral("notes"), QStringLiteral("servo"), QStringLiteral("load"), QStringLiteral("theta_a0")};
    return keys;
}

/// Files the studio saved before the start angle was a key of the format carry it in its own
/// section, `extra.studio.theta_A0`: it becomes `theta_a0` (which wins where both are given),
/// and the section goes when nothing else is left in it.
void migrateStudioStartAngle(DesignDocument &doc)
{
    const QString studioKey = QStringLiteral("studio");
    if (!doc.extra.contains(studioKey) || !doc.extra.value(studioKey).isObject())
        return;
    QJsonObject studio = doc.extra.value(studioKey).toObject();
    const QJsonValue theta = studio.value(QLatin1String("theta_A0"));
    if (!theta.isDouble() || !std::isfinite(theta.toDouble()))
        return;
    if (!doc.thetaA0)
        doc.thetaA0 = theta.toDouble();
    studio.remove(QLatin1String("theta_A0"));
    if (studio.isEmpty())
        doc.extra.remove(studioKey);
    else
        doc.extra.insert(studioKey, studio);
}

/// The optional "servo" and "load" objects; files without them keep the defaults.
std::optional<Error> parseServoAndLoad(const QJsonObject &o, Design &d)
{
    const auto notAnObject = [](const QString &key, const QJsonValue &v) {
        return Error{QCoreApplication::translate("dextra", "%1: must be an object, got %2").arg(key, typeName(v))};
    };
    const QJsonValue servo = o.value(QLatin1String("servo"));
    if (!servo.isUndefined()) {
        if (!servo.isObject())
            return notAnObject(QStringLiteral("servo"), servo);
        const QJsonObject so = servo.toObject();
        FieldReader r(so, QStringLiteral("servo."));
        d.servoModel = r.string("model", d.servoModel);
        d.supplyVoltage = r.number("voltage_v", d.supplyVoltage);
        if (!r.error().isEmpty())
            return Error{r.error()};
        if (const auto spec = servoSpec(d.servoModel, d.supplyVoltage); !spec)
            return Error{(so.contains(QLatin1String("voltage_v")) && servoModels().contains(d.servoModel)
                              ? QStringLiteral("servo.voltage_v: ") : QStringLiteral("servo.model: "))
                         + spec.errorString()};
    }
    const QJsonValue load = o.value(QLatin1String("load"));
    if (!load.isUndefined()) {
        if (!load.isObject())
            return notAnObject(QStringLiteral("load"), load);
        const QJsonObject lo = load.toObject();
        FieldReader r(lo, QStringLiteral("load."));
        d.load.friction = r.number("friction", d.load.friction);
        if (!r.error().isEmpty())
            return Error{r.error()};
        const QJsonValue fingers = lo.value(QLatin1String("fingers"));
        if (!fingers.isUndefined()) {
            if (!fingers.isArray())
                return Error{QCoreApplication::translate("dextra", "load.fingers: must be an array, got %1").arg(typeName(fingers))};
            d.load.fingers.clear();
            const QJsonArray list = fingers.toArray();
            if (list.size() > FingerLoadLimits::maxFingers)
                return Error{QCoreApplication::translate("dextra", "load.fingers: at most %1 fingers, got %2")
                                 .arg(FingerLoadLimits::maxFingers).arg(list.size())};
            for (qsizetype i = 0; i < list.size(); ++i) {
                const QString prefix = QStringLiteral("load.fingers[%1].").arg(i);
                if (!list.at(i).isObject())
                    return Error{QCoreApplication::translate("dextra", "load.fingers[%1]: must be an object, got %2").arg(i).arg(typeName(list.at(i)))};
                const QJsonObject fo = list.at(i).toObject();
                FieldReader f(fo, prefix);
                Finger finger;
                finger.name = f.string("name", QString());
                finger.preload = f.number("preload_n");
                finger.stiffness = f.number("stiffness_n_per_m");
                finger.mass = f.number("mass_kg", 0.0);
                if (!f.error().isEmpty())
                    return Error{f.error()};
                d.load.fingers.push_back(finger);
            }
        }
        if (Status valid = d.load.validate(); !valid)
            return valid.error();
    }
    return std::nullopt;
}

} // namespace

Result<DesignDocument> parseDesignDocument(const QByteArray &json)
{
    auto parsed = json::parseObject(json, QCoreApplication::translate("dextra", "a dextra-design parameter set"));
    if (!parsed)
        return parsed.error();
    const QJsonObject o = parsed.value();

    FieldReader r(o, QString());
    const QString format = r.string("format");
    if (!r.error().isEmpty())
        return Error{r.error()};
    if (format != QLatin1String(kDesignFormatName))
        return Error{QCoreApplication::translate("dextra", "format: expected \"%1\", got \"%2\"").arg(QLatin1String(kDesignFormatName), format)};
    const int version = r.integer("version", 1, 1000000);
    if (!r.error().isEmpty())
        return Error{r.error()};
    if (version > kDesignFormatVersion)
        return Error{QCoreApplication::translate("dextra", "version: %1 is newer than this program reads (%2); update Dextra Studio")
                         .arg(version).arg(kDesignFormatVersion)};

    DesignDocument doc;
    Design &d = doc.design;
    const Design defaults;
    d.geometry.rA = r.number("R_A");
    d.geometry.rB = r.number("R_B");
    d.geometry.h = r.number("H");
    d.geometry.l = r.number("L");
    d.targetPull = r.number("target_pull");
    d.thetaMin = r.number("theta_min");
    d.thetaMax = r.number("theta_max");
    d.gamma = r.number("gamma");
    d.candidates = r.integer("candidates", DesignLimits::minCandidates, DesignLimits::maxCandidates, defaults.candidates);
    const QString solver = r.string("solver", solverName(defaults.solver));
    d.step = r.number("step", defaults.step);
    d.maxStroke = r.number("max_stroke", defaults.maxStroke);
    d.minClearance = r.number("min_clearance", defaults.minClearance);
    if (o.contains(QLatin1String("theta_a0")))
        doc.thetaA0 = r.number("theta_a0");
    doc.notes = r.string("notes", QString());
    if (!r.error().isEmpty())
        return Error{r.error()};
    if (auto s = solverFromName(solver))
        d.solver = *s;
    else
        return Error{QCoreApplication::translate("dextra", "solver: expected \"exact\" or \"paper\", got \"%1\"").arg(solver)};
    if (auto e = parseServoAndLoad(o, d))
        return *e;
    if (Status valid = validateDesign(d); !valid)
        return valid.error();

    const QJsonValue motors = o.value(QLatin1String("motors"));
    if (!motors.isUndefined()) {
        if (!motors.isArray())
            return Error{QCoreApplication::translate("dextra", "motors: must be an array, got %1").arg(typeName(motors))};
        QSet<int> ids;
        const QJsonArray list = motors.toArray();
        for (qsizetype i = 0; i < list.size(); ++i) {
            const QString prefix = QStringLiteral("motors[%1].").arg(i);
            if (!list.at(i).isObject())
                return Error{QCoreApplication::translate("dextra", "motors[%1]: must be an object, got %2").arg(i).arg(typeName(list.at(i)))};
            const QJsonObject mo = list.at(i).toObject();
            FieldReader m(mo, prefix);
            MotorCalibration c = MotorCalibration::defaultFor(static_cast<int>(i));
            c.id = m.integer("id", 0, 253);
            c.stepRef = m.integer("step_ref", 0, kStepsPerTurn - 1, c.stepRef);
            c.thetaRef = m.number("theta_ref", c.thetaRef);
            c.direction = m.integer("direction", -1, 1, c.direction);
            c.minStep = m.integer("min_step", 0, kStepsPerTurn - 1, c.minStep);
            c.maxStep = m.integer("max_step", 0, kStepsPerTurn - 1, c.maxStep);
            if (!m.error().isEmpty())
                return Error{m.error()};
            if (Status valid = c.validate(); !valid)
                return Error{prefix.chopped(1) + QStringLiteral(": ") + valid.errorString()};
            if (ids.contains(c.id))
                return Error{QCoreApplication::translate("dextra", "motors[%1].id: %2 is used twice").arg(i).arg(c.id)};
            ids.insert(c.id);
            doc.motors.push_back(c);
        }
    }
    for (auto it = o.begin(); it != o.end(); ++it)
        if (!knownKeys().contains(it.key()))
            doc.extra.insert(it.key(), it.value());
    migrateStudioStartAngle(doc);
    return doc;
}

Result<DesignDocument> loadDesignDocument(const QString &path)
{
    constexpr qint64 kMaxSize = 16 * 1024 * 1024; // a parameter set is a few hundred bytes
    auto bytes = readFileLimited(path, kMaxSize, QCoreApplication::translate("dextra", "a design file"));
    if (!bytes)
        return bytes.error();
    Result<DesignDocument> doc = parseDesignDocument(bytes.value());
    if (!doc)
        return Error{QStringLiteral("%1: %2").arg(path, doc.errorString())};
    return doc;
}

QByteArray serializeDesignDocument(const DesignDocument &doc)
{
    const Design &d = doc.design;
    QJsonObject o = doc.extra;
    o.insert(QStringLiteral("format"), QLatin1String(kDesignFormatName));
    o.insert(QStringLiteral("version"), kDesignFormatVersion);
    o.insert(QStringLiteral("R_A"), d.geometry.rA);
    o.insert(QStringLiteral("R_B"), d.geometry.rB);
    o.insert(QStringLiteral("H"), d.geometry.h);
    o.insert(QStringLiteral("L"), d.geometry.l);
    o.insert(QStringLiteral("target_pull"), d.targetPull);
    o.insert(QStringLiteral("theta_min"), d.thetaMin);
    o.insert(QStringLiteral("theta_max"), d.thetaMax);
    o.insert(QStringLiteral("gamma"), d.gamma);
    o.insert(QStringLiteral("candidates"), d.candidates);
    o.insert(QStringLiteral("solver"), solverName(d.solver));
    o.insert(QStringLiteral("step"), d.step);
    o.insert(QStringLiteral("max_stroke"), d.maxStroke);
    o.insert(QStringLiteral("min_clearance"), d.minClearance);
    if (doc.thetaA0)
        o.insert(QStringLiteral("theta_a0"), *doc.thetaA0);
    o.insert(QStringLiteral("servo"), QJsonObject{{QStringLiteral("model"), d.servoModel},
                                                  {QStringLiteral("voltage_v"), d.supplyVoltage}});
    QJsonArray fingers;
    for (const Finger &f : d.load.fingers)
        fingers.append(QJsonObject{{QStringLiteral("name"), f.name},
                                   {QStringLiteral("preload_n"), f.preload},
                                   {QStringLiteral("stiffness_n_per_m"), f.stiffness},
                                   {QStringLiteral("mass_kg"), f.mass}});
    o.insert(QStringLiteral("load"), QJsonObject{{QStringLiteral("friction"), d.load.friction},
                                                 {QStringLiteral("fingers"), fingers}});
    if (!doc.motors.empty()) {
        QJsonArray motors;
        for (const MotorCalibration &c : doc.motors)
            motors.append(QJsonObject{{QStringLiteral("id"), c.id},
                                      {QStringLiteral("step_ref"), c.stepRef},
                                      {QStringLiteral("theta_ref"), c.thetaRef},
                                      {QStringLiteral("direction"), c.direction},
                                      {QStringLiteral("min_step"), c.minStep},
                                      {QStringLiteral("max_step"), c.maxStep}});
        o.insert(QStringLiteral("motors"), motors);
    }
    if (!doc.notes.isEmpty())
        o.insert(QStringLiteral("notes"), doc.notes);
    return QJsonDocument(o).toJson(QJsonDocument::Indented);
}

QByteArray compactDesignJson(const DesignDocument &doc)
{
    return QJsonDocument::fromJson(serializeDesignDocument(doc)).toJson(QJsonDocument::Compact);
}

Status saveDesignDocument(const DesignDocument &doc, const QString &path)
{
    return writeFileAtomically(path, serializeDesignDocument(doc));
}

} // namespace dextra
