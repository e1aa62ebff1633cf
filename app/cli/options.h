// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "cli.h"

#include "dextra/bus/session.h"
#include "dextra/design/designfile.h"

#include <QCommandLineParser>
#include <QString>
#include <QStringList>

#include <memory>
#include <optional>

namespace dextra {
struct SpeedTestOptions;
class BusController;
class BusMonitor;
} // namespace dextra

namespace dextra::sim {
class SimulatedHand;
}

/**
 * From command-line options to the core's specs, as every command reads them: a value out of
 * range is a usage error (exit 2) whose one line names the option, the value and the limit.
 */
namespace dextra::cli {

/**
 * Parses `args` with `parser` (help and unknown options included). Returns std::nullopt
 * when parsing succeeded, else the exit code to return (after printing the error or help).
 */
std::optional<int> parseOrExit(QCommandLineParser &parser, const QStringList &args, const QString &positionalSyntax);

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

/// Reads the `--id`, `--extension` and `--flexion` options (when set) into `options`; the exit
/// code after a usage error, nullopt when they are fine.
std::optional<int> speedTestTargetOptions(const QCommandLineParser &parser, SpeedTestOptions &options);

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

} // namespace dextra::cli
