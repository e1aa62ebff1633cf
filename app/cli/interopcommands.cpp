// SPDX-License-Identifier: GPL-3.0-or-later
// The files for other tools and for fabrication (the `export` formats beyond the design's own),
// `import-calibration` and `provenance`.
#include "cli.h"
#include "json.h"
#include "options.h"
#include "toolexport.h"

#include "dextra/design/provenance.h"
#include "dextra/fabrication/drawings.h"
#include "dextra/fabrication/parts.h"
#include "dextra/fabrication/scad.h"
#include "dextra/interop/lerobot.h"
#include "dextra/interop/mjcf.h"
#include "dextra/interop/urdf.h"

#include <QFile>
#include <QFileInfo>

namespace dextra::cli {

namespace {

constexpr qint64 kMaxReadSize = 64 * 1024 * 1024;

Result<QByteArray> readSmallFile(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return Error{QStringLiteral("%1: cannot open (%2)").arg(path, f.errorString())};
    if (f.size() > kMaxReadSize)
        return Error{QStringLiteral("%1: %2 bytes is larger than the limit %3").arg(path).arg(f.size()).arg(kMaxReadSize)};
    return f.readAll();
}

int runImportCalibration(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Read a LeRobot Feetech calibration file into a design's motors (matched by id); the design file is "
        "rewritten atomically."));
    p.addOption({QStringLiteral("out"), QStringLiteral("Write the updated design here instead of DESIGN.json."),
                 QStringLiteral("PATH")});
    if (auto code = parseOrExit(p, args, QStringLiteral("FILE DESIGN.json")))
        return *code;
    const QStringList files = p.positionalArguments();
    if (files.size() != 2)
        return fail(ExitUsage, QStringLiteral("expected a LeRobot calibration file and a design file, got %1 arguments")
                                   .arg(files.size()));
    int code = ExitOk;
    auto doc = loadOrFail(files.at(1), &code);
    if (!doc)
        return code;
    Result<QByteArray> bytes = readSmallFile(files.at(0));
    if (!bytes)
        return fail(ExitInvalid, bytes.errorString());
    Result<DesignDocument> imported = interop::importLeRobotCalibration(*doc, bytes.value());
    if (!imported)
        return fail(ExitInvalid, QStringLiteral("%1: %2").arg(files.at(0), imported.errorString()));
    const QString out = p.isSet(QStringLiteral("out")) ? p.value(QStringLiteral("out")) : files.at(1);
    if (Status s = saveDesignDocument(imported.value(), out); !s)
        return fail(ExitInvalid, s.errorString());
    QJsonArray motors;
    for (const MotorCalibration &c : imported->motors)
        motors.append(QJsonObject{{QStringLiteral("id"), c.id},
                                  {QStringLiteral("step_ref"), c.stepRef},
                                  {QStringLiteral("direction"), c.direction},
                                  {QStringLiteral("min_step"), c.minStep},
                                  {QStringLiteral("max_step"), c.maxStep}});
    printJson({{QStringLiteral("written"), out}, {QStringLiteral("motors"), motors}});
    return ExitOk;
}

int runProvenance(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Tell which design an exported file came from: its provenance line (design, parameter hash, version, "
        "date) and which of the given design files has those parameters. A LeRobot calibration holds no "
        "comment; it matches a design whose export has the same bytes."));
    if (auto code = parseOrExit(p, args, QStringLiteral("FILE [DESIGN.json...]")))
        return *code;
    const QStringList files = p.positionalArguments();
    if (files.isEmpty())
        return fail(ExitUsage, QStringLiteral("expected an exported file"));
    Result<QByteArray> bytes = readSmallFile(files.at(0));
    if (!bytes)
        return fail(ExitInvalid, bytes.errorString());
    const std::optional<Provenance> found = findProvenance(bytes.value());
    QJsonObject out;
    if (found)
        out = provenanceJson(*found);
    QJsonArray matches;
    for (const QString &designPath : files.mid(1)) {
        int code = ExitOk;
        auto doc = loadOrFail(designPath, &code);
        if (!doc)
            return code;
        bool match = false;
        if (found) {
            match = parameterHash(*doc) == found->parameterHash;
        } else {
            Result<QByteArray> again = interop::leRobotCalibration(*doc);
            match = again && again.value() == bytes.value();
        }
        if (match)
            matches.append(designPath);
    }
    if (!found && matches.isEmpty())
        return fail(ExitInvalid, QStringLiteral("%1: no dextra-provenance line%2").arg(
                                     files.at(0), files.size() > 1 ? QStringLiteral(", and no given design exports these bytes")
                                                                   : QString()));
    if (files.size() > 1)
        out.insert(QStringLiteral("matches"), matches);
    printJson(out);
    return ExitOk;
}

} // namespace

QStringList toolExportFormats()
{
    return {QStringLiteral("scad"), QStringLiteral("stl"), QStringLiteral("dxf"), QStringLiteral("svg-parts"), QStringLiteral("mjcf"), QStringLiteral("urdf"),
            QStringLiteral("ros2-control"), QStringLiteral("lerobot")};
}

bool toolExportNeedsStroke(const QString &format)
{
    return format == QLatin1String("mjcf");
}

QString designNameOf(const QString &designPath)
{
    return QFileInfo(designPath).completeBaseName();
}

Result<QByteArray> toolExport(const QString &format, const DesignDocument &doc, const QString &designName,
                              const Stroke *stroke)
{
    const Provenance provenance = provenanceFor(doc, designName);
    if (format == QLatin1String("lerobot"))
        return interop::leRobotCalibration(doc);
    if (format == QLatin1String("urdf"))
        return interop::urdfModel(doc, provenance);
    if (format == QLatin1String("ros2-control"))
        return interop::ros2ControlFragment(doc, provenance);
    if (format == QLatin1String("scad") || format == QLatin1String("stl") || format == QLatin1String("dxf")
        || format == QLatin1String("svg-parts")) {
        // The parts are checked first: nothing is written for a part that cannot be made.
        const fabrication::PartOptions options;
        Result<fabrication::Parts> parts = fabrication::makeParts(doc.design.geometry, options);
        if (!parts)
            return Error{parts.errorString()};
        const QByteArray scad = fabrication::scadSource(doc.design.geometry, options, provenance);
        if (format == QLatin1String("scad"))
            return scad;
        if (format == QLatin1String("dxf"))
            return fabrication::dxfParts(parts.value(), provenance);
        if (format == QLatin1String("svg-parts"))
            return fabrication::svgParts(parts.value(), provenance);
        return fabrication::renderStl(scad, provenance);
    }
    if (format == QLatin1String("mjcf") && stroke)
        return interop::mjcfModel(doc, *stroke, provenance);
    return Error{QStringLiteral("--format: %1 is not an export for other tools").arg(format)};
}

std::vector<Command> interopCommands()
{
    return {
        {QStringLiteral("import-calibration"), QStringLiteral("Read a LeRobot calibration file into a design"),
         runImportCalibration},
        {QStringLiteral("provenance"), QStringLiteral("Which design an exported file came from"), runProvenance},
    };
}

} // namespace dextra::cli
