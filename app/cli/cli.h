// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <functional>
#include <vector>

/**
 * dextra-cli as a library: the commands, what they take (options.h) and what they print
 * (json.h). The executable is a main() around run(); tests call run() in process as well as
 * spawning the program.
 */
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

std::vector<Command> designCommands();     ///< designcommands.cpp
std::vector<Command> handCommands();       ///< handcommands.cpp: ports, scan, jog, log, speedtest
std::vector<Command> playCommands();       ///< playcommands.cpp: play, kiosk
std::vector<Command> recordingCommands();  ///< recordingcommands.cpp: analyze
std::vector<Command> interopCommands();    ///< interopcommands.cpp: import-calibration, provenance
std::vector<Command> backupCommands();     ///< backupcommands.cpp: backup, restore, diff
std::vector<Command> monitorCommands();    ///< monitorcommands.cpp: monitor
std::vector<Command> toleranceCommands();  ///< tolerancecommands.cpp: tolerance, map
/// Every command, in the order `help` lists them.
std::vector<Command> allCommands();

/// Runs `dextra-cli ARGS…` (args[0] the program) as the executable does and returns its exit
/// code. A QCoreApplication must exist. Commands run in the calling thread, one at a time.
int run(const QStringList &args);
/// The running command as a user typed it ("dextra-cli jog"), e.g. for a capture's request source.
QString commandName();

/// What the commands write goes to stdout and stderr, unless a CapturedOutput is alive.
void writeOut(const QByteArray &bytes);
void writeErr(const QByteArray &bytes);
/// Writes a JSON object (indented) or a raw text to stdout.
void printJson(const QJsonObject &object);
void printText(const QByteArray &text);
/// Prints one line "dextra-cli: <message>" on stderr (the message on one line).
void warn(const QString &message);
/// warn(message) and returns `code`.
int fail(ExitCode code, const QString &message);

/// While alive, the commands' stdout and stderr are kept in `out` and `err` instead (one at a time).
class CapturedOutput
{
public:
    CapturedOutput();
    ~CapturedOutput();
    CapturedOutput(const CapturedOutput &) = delete;
    CapturedOutput &operator=(const CapturedOutput &) = delete;
    QByteArray out;
    QByteArray err;
};

} // namespace dextra::cli
