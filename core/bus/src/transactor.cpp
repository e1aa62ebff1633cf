// SPDX-License-Identifier: GPL-3.0-or-later
#include "transactor.h"

#include "dextra/bus/stsprotocol.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace dextra::detail {

using namespace dextra::sts;

namespace {

/// Stalled waits given back per transaction (see exchange()).
constexpr int kMaxStallsPerTransaction = 3;

QString ms(double seconds)
{
    return QString::number(seconds * 1000, 'f', 1);
}

} // namespace

Transactor::Transactor(Transport &transport, const BusOptions &options, SafetyGate &gate)
    : m_transport(transport)
    , m_options(options)
    , m_gate(gate)
{
}

Status Transactor::send(const QByteArray &packet)
{
    if (Status s = m_gate.check(packet); !s) {
        ++m_counters.refused;
        return s;
    }
    if (m_options.echo)
        m_parser.expectEcho(packet);
    if (Status s = m_transport.write(packet); !s)
        return linkError(s.error());
    m_gate.recordWritten(packet);
    return Ok{};
}


Status Transactor::linkError(const Error &e)
{
    m_linkLost = true;
    return e;
}


void Transactor::drain()
{
    // Until the line has been silent for drainTime: a reply that comes just after the timeout
    // is read here, not taken for the next transaction's.
    const double limit = m_transport.now() + m_options.drainLimit;
    double quietFrom = m_transport.now();
    for (;;) {
        const double t = m_transport.now();
        const double left = std::min(quietFrom + m_options.drainTime, limit) - t;
        if (left <= 0)
            break;
        auto bytes = m_transport.read(left);
        if (!bytes)
            break;
        if (!bytes->isEmpty()) {
            m_counters.drainedBytes += std::uint64_t(bytes->size());
            quietFrom = m_transport.now();
        }
        m_parser.feed(*bytes);
    }
    while (m_parser.next(true))
        ++m_counters.wrongId; // a late frame: it belongs to no transaction any more
    m_parser.clear();
}


void Transactor::rememberId(int id)
{
    if (std::find(m_known.begin(), m_known.end(), id) == m_known.end())
        m_known.push_back(id);
}


double Transactor::wireTime(int bytes) const
{
    const int baud = m_transport.baud();
    return wireTimeMicros(bytes, baud > 0 ? baud : sts::kDefaultBaud) * 1e-6;
}


std::uint64_t Transactor::damageCount() const
{
    const ParserCounters &pc = m_parser.counters();
    return pc.rejected() + pc.garbageBytes + pc.echoMismatch + m_counters.wrongId;
}


Result<std::vector<std::optional<Packet>>> Transactor::exchange(const QByteArray &packet, const std::vector<int> &ids,
                                                                  int dataLength, double timeout, bool probe)
{
    // Stale bytes from an earlier transaction must not be taken for this one's reply.
    if (auto stale = m_transport.read(0); stale && !stale->isEmpty()) {
        m_counters.drainedBytes += std::uint64_t(stale->size());
        m_parser.feed(*stale);
        while (m_parser.next(true))
            ++m_counters.wrongId;
        m_parser.clear();
    }
    // The reply must match the request: its length byte (the register span), and below its
    // ID and its place in the order of the request.
    m_parser.setExpectedLengthByte(ids.empty() ? 0 : dataLength + 2);
    const std::uint64_t damageBefore = damageCount();
    const double sent = m_transport.now();
    if (Status s = send(packet); !s)
        return s.error();
    ++m_counters.transactions;
    // No byte of a reply can be here before the request and the reply's header have crossed
    // the wire: a frame complete earlier was sent before this request.
    const double earliestReply = sent + wireTime(int(packet.size()) + 6);
    const int expectedBytes = int(ids.size()) * (dataLength + 6);
    int receivedBytes = 0;
    std::vector<std::optional<Packet>> results(ids.size());
    double waitStart = m_transport.now();
    double asked = 0;
    int stalls = 0;
    bool graced = false;
    // The timeout is the servos' part: the bytes' own time on the wire at the link's rate (the
    // request, an adapter's echo of it, the replies) comes on top, or at 38 400 baud a backup's
    // 70-byte reply (18 ms) would never fit a 5 ms timeout.
    const int wireBytes = int(packet.size()) * (m_options.echo ? 2 : 1) + expectedBytes;
    double deadline = waitStart + (timeout > 0 ? timeout : m_options.timeout) + wireTime(wireBytes);
    std::size_t cursor = 0;
    bool spanComplete = false; // the replies are over (some damaged): nothing more will come
    for (;;) {
        while (auto p = m_parser.next(cursor + 1 >= ids.size())) {
            // Strict forward walk: a frame must come from an ID at or after the cursor.
            const auto it = std::find(ids.begin() + std::ptrdiff_t(cursor), ids.end(), int(p->id));
            if (it == ids.end()) {
                ++m_counters.wrongId;
                continue;
            }
            if (p->code != 0)
                ++m_counters.servoErrors;
            cursor = std::size_t(it - ids.begin());
            results[cursor] = *p;
            ++cursor;
        }
        const bool echoDone = !m_options.echo || !m_parser.echoPending();
        if (cursor >= ids.size() && echoDone) {
            spanComplete = true; // the last reply came: the ones before it were damaged
            break;
        }
        const bool damaged = damageCount() != damageBefore;
        // Damaged bytes and (all but a few dropped) the whole reply span are here: the frames
        // still missing were among the damaged ones, and nothing more is coming.
        if (damaged && !m_options.echo && receivedBytes >= expectedBytes - 3) {
            spanComplete = true;
            break;
        }
        // A wait that came back much later than asked means this process was not running
        // (descheduled, a VM pause), and the other end — a simulator on a pty, a USB adapter
        // on the same machine — most likely stood still as well. The timeout counts waiting
        // time: the whole stalled wait is given back (a few times at most per transaction,
        // so a clock that is always late cannot keep a transaction open).
        const double t = m_transport.now();
        if (t - waitStart - asked > m_options.stallTolerance && stalls < kMaxStallsPerTransaction) {
            deadline += t - waitStart;
            ++stalls;
            ++m_counters.stalls;
        }
        double left = deadline - t;
        if (left <= 0 && !graced && !probe && m_options.lateReplyGrace > 0 && cursor < ids.size()
            && lateReplyLikely(ids, results, damaged)) {
            graced = true;
            deadline += m_options.lateReplyGrace;
            left = deadline - t;
        }
        if (left <= 0)
            break;
        waitStart = t;
        asked = left;
        auto bytes = m_transport.read(left);
        if (!bytes)
            return linkError(bytes.error()).error();
        if (!bytes->isEmpty() && !m_options.echo && m_transport.now() < earliestReply) {
            // Too early to be this request's reply: the tail of an earlier one.
            m_counters.drainedBytes += std::uint64_t(bytes->size());
            ++m_counters.stale;
            continue;
        }
        receivedBytes += int(bytes->size());
        m_parser.feed(*bytes);
        if (!bytes->isEmpty()) { // bytes came: from here on the process is expected to run
            waitStart = m_transport.now();
            asked = 0;
        }
    }
    // A frame held for the bytes after it (its tail looked like a header) gets its verdict.
    if (cursor < ids.size())
        if (auto p = m_parser.next(true)) {
            const auto it = std::find(ids.begin() + std::ptrdiff_t(cursor), ids.end(), int(p->id));
            if (it != ids.end())
                results[std::size_t(it - ids.begin())] = *p;
            else
                ++m_counters.wrongId;
        }
    m_lastReplyBytes = receivedBytes;
    for (std::size_t i = 0; i < ids.size(); ++i)
        m_answeredLast[ids[i]] = results[i].has_value();
    const auto missing = std::count(results.begin(), results.end(), std::nullopt);
    if (graced) {
        if (missing == 0)
            ++m_counters.lateReplies;
        else
            m_graceBudget -= m_options.lateReplyGrace; // waited for nothing
    }
    if (damageCount() != damageBefore)
        noteNoise();
    if (missing > 0) {
        (probe ? m_counters.scanSilent : m_counters.timeouts) += std::uint64_t(missing);
        // A timeout leaves the missing replies possibly still on their way: wait them out.
        // With the whole span received there is nothing left to come.
        if (!spanComplete)
            drain();
    }
    return results;
}


bool Transactor::lateReplyLikely(const std::vector<int> &ids, const std::vector<std::optional<Packet>> &results,
                                    bool damaged)
{
    // Nothing may suggest the reply came damaged: no rejected or garbage bytes and no partial
    // frame (a byte lost on the wire would leave one waiting for ever), and the bus has not
    // been noisy lately: on a noisy bus a silent reply is a corrupted request far more often
    // than a late answer ...
    if (damaged || m_parser.buffered() != 0 || noisy())
        return false;
    // ... every missing servo answered its previous transaction (see BusOptions) ...
    for (std::size_t i = 0; i < ids.size(); ++i) {
        const auto it = m_answeredLast.find(ids[i]);
        if (!results[i] && (it == m_answeredLast.end() || !it->second))
            return false;
    }
    // ... and the budget of graces that brought nothing is not spent.
    const double t = m_transport.now();
    if (m_graceBudget < -0.5) // the first time: a full budget
        m_graceBudget = m_options.lateReplyGrace;
    else
        m_graceBudget = std::min(m_options.lateReplyGrace,
                                 m_graceBudget + (t - m_graceBudgetTime) * m_options.graceBudgetShare);
    m_graceBudgetTime = t;
    return m_graceBudget >= m_options.lateReplyGrace - 1e-9;
}


bool Transactor::acceptFeedback(int id, int address, const QByteArray &data)
{
    if (address + data.size() <= RegPresentPosition || address > RegStatus)
        return true; // no feedback register in the span
    if (FeedbackCheck::outOfRange(address, data)) {
        ++m_counters.implausible;
        noteNoise();
        (void)m_feedback.agreesWithPrevious(id, address, data, m_transport.now());
        return false;
    }
    const bool agrees = m_feedback.agreesWithPrevious(id, address, data, m_transport.now());
    if (noisy() && !agrees) {
        ++m_counters.unconfirmed;
        return false;
    }
    return true;
}


Result<Packet> Transactor::request(const QByteArray &packet, int id, int dataLength, double timeout)
{
    const double t = timeout > 0 ? timeout : m_options.timeout;
    const int attempts = 1 + std::max(0, m_options.retries);
    for (int a = 0; a < attempts; ++a) {
        if (a > 0)
            ++m_counters.retries;
        auto r = exchange(packet, {id}, dataLength, t);
        if (!r)
            return r.error();
        if (r.value()[0]) {
            rememberId(id);
            return *r.value()[0];
        }
    }
    return Error{QCoreApplication::translate("dextra", "servo %1 did not answer within %2 ms (%3 attempts)").arg(id).arg(ms(t)).arg(attempts)};
}


Result<std::vector<SyncReadItem>> Transactor::syncRead(int address, int length, const std::vector<int> &ids)
{
    if (ids.empty() || ids.size() > 30)
        return Error{QCoreApplication::translate("dextra", "sync read of %1 servos: 1…30 allowed").arg(ids.size())};
    std::vector<std::uint8_t> raw;
    for (int id : ids)
        raw.push_back(std::uint8_t(id));
    // The exchange waits the wire time of the request and all replies plus the usual timeout
    // as margin, or (adaptive) plus what this bus's replies have taken beyond their wire time.
    const double wire = wireTime(int(8 + ids.size()) + int(ids.size()) * (length + 6));
    double timeout = m_options.timeout;
    const auto known = m_turnaround.find(ids.size());
    if (m_options.adaptiveTimeout && known != m_turnaround.end())
        timeout = std::min(timeout, known->second.smoothed + std::max(m_options.adaptiveFloor, 4 * known->second.deviation));
    const double sent = m_transport.now();
    const std::uint64_t stallsBefore = m_counters.stalls;
    const std::uint64_t damageBefore = damageCount();
    auto r = exchange(syncReadPacket(std::uint8_t(address), std::uint8_t(length), raw), ids, length, timeout);
    if (!r)
        return r.error();
    // Only a clean, complete exchange measures the bus: a stall of this process or a damaged
    // reply says nothing about how long the servos take.
    const bool complete = std::all_of(r.value().begin(), r.value().end(), [](const auto &p) { return p.has_value(); });
    if (complete && m_counters.stalls == stallsBefore && damageCount() == damageBefore) {
        const double sample = std::max(0.0, m_transport.now() - sent - wire);
        const auto [it, first] = m_turnaround.try_emplace(ids.size(), Turnaround{sample, sample / 2});
        if (!first) { // RFC 6298 §2.3, with its gains 1/4 and 1/8
            it->second.deviation = 0.75 * it->second.deviation + 0.25 * std::abs(it->second.smoothed - sample);
            it->second.smoothed = 0.875 * it->second.smoothed + 0.125 * sample;
        }
    } else if (!complete && m_lastReplyBytes == 0 && known != m_turnaround.end()) {
        // Back off (RFC 6298 §5.5) after a read that brought nothing at all: if the replies now
        // take longer (a slower baud rate, a busier host) the wait grows back towards `timeout`
        // within a few such reads, and complete ones measure the bus again. Damaged bytes came
        // in time: they say nothing against the wait.
        known->second.deviation = std::clamp(2 * known->second.deviation, m_options.adaptiveFloor / 4, m_options.timeout / 4);
    }
    std::vector<SyncReadItem> out;
    for (std::size_t i = 0; i < ids.size(); ++i) {
        SyncReadItem item;
        item.id = ids[i];
        if (const auto &p = r.value()[i]) {
            if (acceptFeedback(ids[i], address, p->params)) {
                item.ok = true;
                item.status = p->code;
                item.data = p->params;
                rememberId(ids[i]);
            }
        }
        out.push_back(item);
    }
    return out;
}

void Transactor::noteImplausible()
{
    ++m_counters.implausible;
    noteNoise();
}

void Transactor::forgetIds(int first, int last)
{
    std::erase_if(m_known, [&](int id) { return id >= first && id <= last; });
}

BusCounters &Transactor::counters()
{
    m_counters.parser = m_parser.counters();
    return m_counters;
}

void Transactor::resetCounters()
{
    m_counters = {};
    m_parser.resetCounters();
}

} // namespace dextra::detail
