// SPDX-License-Identifier: GPL-3.0-or-later
// A bus capture's requests replayed into the simulated hand: does the simulator answer what
// the real bus answered?
#include "dextra/sim/replay.h"

#include "dextra/bus/busmonitor.h"
#include "dextra/bus/stsprotocol.h"
#include "dextra/sim/simtransport.h"

#include <QCoreApplication>
#include <QFile>

namespace dextra {

namespace {

/// The longest capture a replay simulates: an hour of bus time takes about ten seconds.
constexpr double kMaxReplaySpan = 3600.0;

struct CapturedRequest
{
    int line = 0;
    double time = 0;
    QByteArray request;
    std::vector<QByteArray> replies; ///< the whole frames captured after it
};

} // namespace

Result<CaptureReplay> replayCapture(const QString &path)
{
    const auto tr = [](const char *text) { return QCoreApplication::translate("dextra", text); };
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text))
        return Error{tr("%1: cannot read (%2)").arg(path, file.errorString())};
    auto frames = readCapture(file, path);
    if (!frames)
        return frames.error();
    std::vector<CapturedRequest> requests;
    for (const CapturedFrame &c : *frames) {
        const BusFrame &f = c.frame;
        if (f.direction == BusFrame::Direction::Request) {
            // The replay simulates every second between the requests (at a few hundred times
            // real time), so a capture spanning days would hang it.
            if (!requests.empty() && f.time - requests.front().time > kMaxReplaySpan)
                return Error{tr("%1 line %2: time_us %3 is %4 s after the first request, more than the %5 s a replay covers")
                                 .arg(path).arg(c.line).arg(std::llround(f.time * 1e6))
                                 .arg(f.time - requests.front().time, 0, 'f', 0).arg(kMaxReplaySpan, 0, 'f', 0)};
            requests.push_back({c.line, f.time, f.raw, {}});
        } else if (f.verdict == BusFrame::Verdict::Ok && !requests.empty()) {
            requests.back().replies.push_back(f.raw);
        }
    }
    SimTransport sim(sim::HandConfig::builtHand(), SimTransport::Clock::Virtual);
    if (Status s = sim.open(); !s)
        return s.error();
    CaptureReplay out;
    const double start = requests.empty() ? 0 : requests.front().time;
    for (const CapturedRequest &r : requests) {
        sim.waitUntil(r.time - start);
        if (Status s = sim.write(r.request); !s)
            return s.error();
        ++out.requests;
        // Its replies: whole frames until as many as captured came, or 20 ms of silence
        // (1 ms when none was captured, so a broadcast does not delay the next request).
        sts::PacketParser parser(sts::PacketParser::Mode::Status);
        std::vector<QByteArray> replies;
        const std::size_t expected = r.replies.size();
        while (true) {
            auto bytes = sim.read(expected > 0 ? 0.02 : 0.001);
            if (!bytes)
                return bytes.error();
            if (bytes->isEmpty())
                break;
            parser.feed(*bytes);
            while (auto p = parser.next(replies.size() + 1 >= expected))
                replies.push_back(sts::frame(p->id, p->code, p->params));
            if (expected > 0 && replies.size() >= expected)
                break;
        }
        if (replies == r.replies) {
            ++out.matched;
        } else if (out.mismatches.size() < 20) {
            QStringList got, want;
            for (const QByteArray &b : replies)
                got << hexBytes(b);
            for (const QByteArray &b : r.replies)
                want << hexBytes(b);
            out.mismatches << tr("line %1 (%2): captured [%3], simulator [%4]")
                                  .arg(r.line)
                                  .arg(hexBytes(r.request), want.join(QStringLiteral(" | ")),
                                       got.join(QStringLiteral(" | ")));
        }
    }
    return out;
}

} // namespace dextra
