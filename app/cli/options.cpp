// SPDX-License-Identifier: GPL-3.0-or-later
#include "options.h"

#include "dextra/bus/speedtest.h"
#include "dextra/bus/stsprotocol.h"

#include <cmath>

namespace dextra::cli {

std::optional<int> parseOrExit(QCommandLineParser &parser, const QStringList &args, const QString &positionalSyntax)
{
    const QCommandLineOption help(QStringList{QStringLiteral("h"), QStringLiteral("help")},
                                  QStringLiteral("Show this help."));
    parser.addOption(help);
    if (!parser.parse(args))
        return fail(ExitUsage, parser.errorText());
    if (parser.isSet(help)) {
        // QCommandLineParser names the program by the path it was started with and lists
        // positional arguments only with a description; the usage line says it all, as the
        // user types it.
        const QString command = args.isEmpty() ? QString() : args.constFirst().section(QLatin1Char(' '), -1);
        QString usage = QStringLiteral("Usage: dextra-cli %1 [options]").arg(command);
        if (!positionalSyntax.isEmpty())
            usage += QLatin1Char(' ') + positionalSyntax;
        const QString text = parser.helpText();
        writeOut((usage + text.mid(text.indexOf(QLatin1Char('\n')))).toUtf8());
        return ExitOk;
    }
    return std::nullopt;
}

std::optional<double> doubleOption(const QCommandLineParser &parser, const QString &name)
{
    bool ok = false;
    const QString text = parser.value(name);
    const double v = text.toDouble(&ok);
    if (!ok || !std::isfinite(v)) {
        fail(ExitUsage, QStringLiteral("--%1: expected a finite number, got '%2'").arg(name, text));
        return std::nullopt;
    }
    return v;
}

std::optional<int> positiveOption(const QCommandLineParser &parser, const QString &name, double max,
                                  const QString &unit, double &target)
{
    if (!parser.isSet(name))
        return std::nullopt;
    const std::optional<double> v = doubleOption(parser, name);
    if (!v)
        return ExitUsage;
    if (*v <= 0 || *v > max)
        return fail(ExitUsage, QStringLiteral("--%1: must be in (0, %2] %3, got %4").arg(name).arg(max).arg(unit).arg(*v));
    target = *v;
    return std::nullopt;
}

std::optional<int> intOption(const QCommandLineParser &parser, const QString &name, int lo, int hi)
{
    bool ok = false;
    const QString text = parser.value(name);
    const int v = text.toInt(&ok);
    if (!ok || v < lo || v > hi) {
        fail(ExitUsage, QStringLiteral("--%1: expected an integer in [%2, %3], got '%4'").arg(name).arg(lo).arg(hi).arg(text));
        return std::nullopt;
    }
    return v;
}

std::optional<DesignDocument> loadOrFail(const QString &path, int *exitCode)
{
    Result<DesignDocument> doc = loadDesignDocument(path);
    if (!doc) {
        *exitCode = fail(ExitInvalid, doc.errorString());
        return std::nullopt;
    }
    return std::move(doc).value();
}

std::optional<DesignDocument> loadPositionalDesign(const QCommandLineParser &parser, int *exitCode)
{
    const QStringList files = parser.positionalArguments();
    if (files.size() != 1) {
        *exitCode = fail(ExitUsage, QStringLiteral("expected exactly one design file, got %1 arguments").arg(files.size()));
        return std::nullopt;
    }
    return loadOrFail(files.constFirst(), exitCode);
}

std::optional<int> speedTestTargetOptions(const QCommandLineParser &p, SpeedTestOptions &o)
{
    if (p.isSet(QStringLiteral("id"))) {
        auto v = intOption(p, QStringLiteral("id"), 0, sts::kMaxId);
        if (!v)
            return ExitUsage;
        o.id = *v;
    }
    for (const auto &[name, field] : {std::pair{QStringLiteral("extension"), &o.extensionStep},
                                      std::pair{QStringLiteral("flexion"), &o.flexionStep}}) {
        if (p.isSet(name)) {
            auto v = intOption(p, name, 0, 4095);
            if (!v)
                return ExitUsage;
            *field = *v;
        }
    }
    return std::nullopt;
}

} // namespace dextra::cli
