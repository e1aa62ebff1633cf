// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/bus/session.h"
#include "dextra/design/designfile.h"
#include "dextra/design/design.h"

#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <functional>
#include <optional>
#include <vector>

#include <memory>

namespace dextra {
struct SpeedTestOptions;
struct SpeedTestResult;
struct BusCounters;
class BusController;
class BusMonitor;
class Transport;
}

namespace dextra::sim {
class SimulatedHand;
}

namespace dextra::cli {

/// Exit codes every subcommand keeps (scripts rely on them).
enum ExitCode { ExitOk = 0, ExitInvalid = 1, ExitUsage = 2 };

/// A subcommand: `args` starts with the program name followed by the subcommand's own words.
struct Command
{
    QString name;
    QString summary;
    std::function<int(const QStringList &args)> run;
};

std::vector<Command> designCommands(); ///< designcommands.cpp
std::vector<Command> handCommands(); ///< handcommands.cpp
std::vector<Command> playCommands(); ///< playcommands.cpp
std::vector<Command> recordingCommands(); ///< recordingcommands.cpp
std::vector<Command> interopCommands(); ///< interopcommands.cpp: import-calibration, provenance
std::vector<Command> backupCommands(); ///< backupcommands.cpp: backup, restore, diff
std::vector<Command> monitorCommands(); ///< monitorcommands.cpp: monitor
std::vector<Command> toleranceCommands(); ///< tolerancecommands.cpp: tolerance, map

/// The bus session of a hand command on --port, with the design's calibrations, run
/// synchronously in the command's thread (handcommands.cpp).
struct HandSession
{
    std::shared_ptr<BusMonitor> monitor; ///< --capture: every frame to a file (outlives the bus's last words)
    sim::SimulatedHand *simulator = nullptr; ///< the hand behind --port sim
    std::unique_ptr<BusSession> session;
    std::optional<DesignDocument> doc;
    QString port;
    int baud = 1000000;

    /// The open link's controller (the session keeps it until the command ends).
    BusController &bus() { return *session->controller(); }
};
/// --port, --baud, --echo, --timeout, --design and --capture, as every hand command takes them.
void addHandPortOptions(QCommandLineParser &parser);
/// Opens --port; the exit code after printing the error, nullopt when the bus is open.
std::optional<int> openHandSession(const QCommandLineParser &parser, HandSession &session, bool needDesignLimits = true);
/// The bus's fault counters as every hand command prints them under "bus".
QJsonObject busCountersJson(const BusCounters &counters);

/// The `export` formats for other tools and fabrication (interopcommands.cpp).
QStringList toolExportFormats();
bool toolExportNeedsStroke(const QString &format);
/// The design's name in provenance lines: its file's base name.
QString designNameOf(const QString &designPath);
/// The bytes of one tool format; `stroke` is the chosen stroke where the format needs one.
Result<QByteArray> toolExport(const QString &format, const DesignDocument &doc, const QString &designName,
                              const Stroke *stroke);

/// Prints one line "dextra-cli: <message>" on stderr and returns `code`.
int fail(ExitCode code, const QString &message);

/**
 * Parses `args` with `parser` (help and unknown options included). Returns std::nullopt
 * when parsing succeeded, else the exit code to return (after printing the error or help).
 */
std::optional<int> parseOrExit(QCommandLineParser &parser, const QStringList &args,
                               const QString &positionalSyntax);

/// Parses an option's value as a finite double; nullopt after printing a usage error.
std::optional<double> doubleOption(const QCommandLineParser &parser, const QString &name);
/// When `name` is set, parses it into `target` as a number in (0, max] `unit`. Returns the exit
/// code after printing a usage error, std::nullopt when the option is fine or absent.
std::optional<int> positiveOption(const QCommandLineParser &parser, const QString &name, double max,
                                  const QString &unit, double &target);
/// Parses an option's value as an int within [lo, hi]; nullopt after printing a usage error.
std::optional<int> intOption(const QCommandLineParser &parser, const QString &name, int lo, int hi);

/// Loads a design file; prints the file's error (exit 1) when it fails.
std::optional<DesignDocument> loadOrFail(const QString &path, int *exitCode);
/// loadOrFail() of the command's one positional design file (a usage error for none or several).
std::optional<DesignDocument> loadPositionalDesign(const QCommandLineParser &parser, int *exitCode);

/// Writes a JSON object (indented) or a raw text to stdout.
void printJson(const QJsonObject &object);
void printText(const QByteArray &text);

/// Every double that reaches output goes through here: non-finite values are a bug.
QJsonValue number(double v);

/// The speed test's per-trial timings, summary, outlier rule and thresholds as `speedtest`
/// prints them (handcommands.cpp); `analyze --speedtest` prints the same object.
QJsonObject speedTestJson(const SpeedTestResult &result, double low, double high);
/// Reads the `--id`, `--extension` and `--flexion` options (when set) into `options`; the exit
/// code after a usage error, nullopt when they are fine.
std::optional<int> speedTestTargetOptions(const QCommandLineParser &parser, SpeedTestOptions &options);

} // namespace dextra::cli
