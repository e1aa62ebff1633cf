// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli.h"

#include <QJsonDocument>

#include <algorithm>
#include <cstdio>
#include <utility>

namespace dextra::cli {

namespace {

// Installed by packaging/packaging.cmake; CPack's Debian package installs under /usr.
constexpr const char *kExampleDesignsDir = "/usr/share/dextra-studio/designs/";
constexpr std::pair<const char *, const char *> kExampleDesigns[] = {
    {"table3.json", "the built hand (Table III)"},
    {"table4-short-lever.json", "Table IV's short lever, R_A = 0.0586 m (compare it with table3.json)"},
};

CapturedOutput *g_captured = nullptr;
QString g_command;

void write(FILE *stream, const QByteArray &bytes)
{
    std::fwrite(bytes.constData(), 1, std::size_t(bytes.size()), stream);
    std::fflush(stream);
}

void printUsage(const std::vector<Command> &commands)
{
    QString text = QStringLiteral("Usage: dextra-cli <command> [options]\n\nCommands:\n");
    qsizetype width = 0;
    for (const Command &c : commands)
        width = std::max(width, c.name.size() + 2);
    for (const Command &c : commands)
        text += QStringLiteral("  ") + c.name.leftJustified(width) + c.summary + QLatin1Char('\n');
    text += QStringLiteral("\n`dextra-cli <command> --help` describes a command. Exit codes: 0 ok, "
                           "1 invalid or infeasible design, 2 usage error.\n"
                           "\nExample designs to start from (in %1 with the package, resources/designs/ in the source tree):\n")
                .arg(QString::fromUtf8(kExampleDesignsDir));
    for (const auto &[file, what] : kExampleDesigns)
        text += QStringLiteral("  ") + QString::fromUtf8(file).leftJustified(24) + QString::fromUtf8(what) + QLatin1Char('\n');
    writeOut(text.toUtf8());
}

} // namespace

std::vector<Command> allCommands()
{
    std::vector<Command> commands = designCommands();
    for (auto family : {handCommands, playCommands, recordingCommands, interopCommands, backupCommands, monitorCommands,
                        toleranceCommands})
        for (Command &c : family())
            commands.push_back(std::move(c));
    return commands;
}

int run(const QStringList &args)
{
    const std::vector<Command> commands = allCommands();
    if (args.size() < 2)
        return fail(ExitUsage, QStringLiteral("no command given (see 'dextra-cli help')"));
    const QString name = args.at(1);
    if (name == QLatin1String("--version") || name == QLatin1String("-v")) {
        writeOut("dextra-cli " DEXTRA_VERSION "\n");
        return ExitOk;
    }
    if (name == QLatin1String("help") || name == QLatin1String("--help") || name == QLatin1String("-h")) {
        printUsage(commands);
        return ExitOk;
    }
    for (const Command &c : commands) {
        if (c.name == name) {
            // The subcommand parses "<program> <subcommand words…>" as its own command line.
            QStringList own = args.mid(2);
            own.prepend(args.at(0) + QLatin1Char(' ') + name);
            g_command = QStringLiteral("dextra-cli ") + name;
            const int code = c.run(own);
            g_command.clear();
            return code;
        }
    }
    return fail(ExitUsage, QStringLiteral("unknown command '%1' (see 'dextra-cli help')").arg(name));
}

QString commandName()
{
    return g_command;
}

void writeOut(const QByteArray &bytes)
{
    if (g_captured)
        g_captured->out += bytes;
    else
        write(stdout, bytes);
}

void writeErr(const QByteArray &bytes)
{
    if (g_captured)
        g_captured->err += bytes;
    else
        write(stderr, bytes);
}

void printJson(const QJsonObject &object)
{
    writeOut(QJsonDocument(object).toJson(QJsonDocument::Indented));
}

void printText(const QByteArray &text)
{
    writeOut(text);
}

void warn(const QString &message)
{
    QString line = message;
    line.replace(QLatin1Char('\n'), QLatin1Char(' ')); // one line, always
    writeErr("dextra-cli: " + line.toUtf8() + '\n');
}

int fail(ExitCode code, const QString &message)
{
    warn(message);
    return code;
}

CapturedOutput::CapturedOutput()
{
    Q_ASSERT(!g_captured);
    g_captured = this;
}

CapturedOutput::~CapturedOutput()
{
    g_captured = nullptr;
}

} // namespace dextra::cli
