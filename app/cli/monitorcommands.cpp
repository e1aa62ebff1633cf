// SPDX-License-Identifier: GPL-3.0-or-later
// `dextra-cli monitor CAPTURE`: the bus monitor's table for a capture that any hand command
// (`--capture FILE`) or the Control workspace's monitor wrote, with the monitor's filters.
#include "cli.h"
#include "json.h"
#include "options.h"

#include "dextra/bus/busmonitor.h"
#include "dextra/bus/stsprotocol.h"

#include <QFile>
#include <QJsonArray>

#include <cmath>

namespace dextra::cli {

namespace {

QString frameText(const BusFrame &f)
{
    const bool request = f.direction == BusFrame::Direction::Request;
    const QString id = f.id >= 0 ? QString::number(f.id) : QStringLiteral("-");
    const QString instruction = !request ? QString() : instructionName(f.code);
    const QString rtt = f.roundTrip >= 0 ? QString::number(std::llround(f.roundTrip * 1e6)) : QStringLiteral("-");
    return QStringLiteral("%1 %2 %3 %4 %5 %6 %7 %8 | %9")
        .arg(std::llround(f.time * 1e6), 12)
        .arg(request ? QStringLiteral("tx") : QStringLiteral("rx"))
        .arg(id, 3)
        .arg(instruction, -10)
        .arg(rtt, 6)
        .arg(f.verdict == BusFrame::Verdict::Ok ? QStringLiteral("ok") : f.reason, -8)
        .arg(f.source.isEmpty() ? QStringLiteral("-") : f.source, -16)
        .arg(f.decoded, hexBytes(f.raw));
}

int runMonitor(const QStringList &args)
{
    QCommandLineParser p;
    p.addOption({QStringLiteral("id"), QStringLiteral("Only frames of this servo ID."), QStringLiteral("N")});
    p.addOption({QStringLiteral("instruction"),
                 QStringLiteral("Only this instruction and its replies: PING, READ, WRITE, REG_WRITE, ACTION, RECOVERY, "
                                "SYNC_READ or SYNC_WRITE."),
                 QStringLiteral("NAME")});
    p.addOption({QStringLiteral("errors"), QStringLiteral("Only rejected bytes and replies with a status bit set.")});
    p.addOption({QStringLiteral("json"), QStringLiteral("One JSON object: the frames shown and the counts.")});
    p.addPositionalArgument(QStringLiteral("CAPTURE"), QStringLiteral("A bus capture."));
    if (auto exit = parseOrExit(p, args, QStringLiteral("CAPTURE")))
        return *exit;
    if (p.positionalArguments().size() != 1)
        return fail(ExitUsage, QStringLiteral("expected one bus capture, got %1 arguments").arg(p.positionalArguments().size()));

    FrameFilter filter;
    if (p.isSet(QStringLiteral("id"))) {
        auto id = intOption(p, QStringLiteral("id"), 0, sts::kBroadcastId);
        if (!id)
            return ExitUsage;
        filter.id = *id;
    }
    if (p.isSet(QStringLiteral("instruction"))) {
        const QString name = p.value(QStringLiteral("instruction")).toUpper();
        QStringList known;
        for (const sts::Instruction i : {sts::Instruction::Ping, sts::Instruction::Read, sts::Instruction::Write,
                                         sts::Instruction::RegWrite, sts::Instruction::Action, sts::Instruction::Recovery,
                                         sts::Instruction::SyncRead, sts::Instruction::SyncWrite}) {
            known << instructionName(int(i));
            if (known.last() == name)
                filter.instruction = int(i);
        }
        if (filter.instruction < 0)
            return fail(ExitUsage, QStringLiteral("--instruction: unknown '%1' (known: %2)")
                                       .arg(p.value(QStringLiteral("instruction")), known.join(QStringLiteral(", "))));
    }
    filter.errorsOnly = p.isSet(QStringLiteral("errors"));

    const QString path = p.positionalArguments().constFirst();
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return fail(ExitInvalid, QStringLiteral("%1: %2").arg(path, file.errorString()));
    auto read = readCapture(file, path);
    if (!read)
        return fail(ExitInvalid, read.errorString());
    std::vector<CapturedFrame> frames = std::move(read).value();

    // Each reply is decoded against the request it answers, as the live monitor does.
    QByteArray request;
    QJsonArray shown;
    QByteArray text;
    const bool json = p.isSet(QStringLiteral("json"));
    if (!json)
        text += QStringLiteral("%1 dir  id %2    rtt verdict  %3 decoded | bytes\n")
                    .arg(QStringLiteral("time_us"), 12)
                    .arg(QStringLiteral("instr"), -10)
                    .arg(QStringLiteral("source"), -16)
                    .toUtf8();
    int rejected = 0;
    int count = 0;
    for (CapturedFrame &c : frames) {
        BusFrame &f = c.frame;
        const bool isRequest = f.direction == BusFrame::Direction::Request;
        f.decoded = decodeFrame(f, isRequest ? QByteArray() : request);
        if (isRequest)
            request = f.raw;
        rejected += f.verdict == BusFrame::Verdict::Rejected ? 1 : 0;
        if (!filter.accepts(f))
            continue;
        ++count;
        if (json)
            shown.append(frameJson(f));
        else
            text += frameText(f).toUtf8() + '\n';
    }
    if (json) {
        printJson({{QStringLiteral("capture"), path},
                   {QStringLiteral("frames"), int(frames.size())},
                   {QStringLiteral("rejected"), rejected},
                   {QStringLiteral("shown"), count},
                   {QStringLiteral("items"), shown}});
    } else {
        text += QStringLiteral("%1 of %2 frames shown, %3 rejected\n").arg(count).arg(frames.size()).arg(rejected).toUtf8();
        printText(text);
    }
    return ExitOk;
}

} // namespace

std::vector<Command> monitorCommands()
{
    return {{QStringLiteral("monitor"), QStringLiteral("Show a bus capture frame by frame, filtered by ID, instruction or errors"),
             runMonitor}};
}

} // namespace dextra::cli
