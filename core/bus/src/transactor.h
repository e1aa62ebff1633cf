// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "feedbackcheck.h"
#include "safetygate.h"

#include "dextra/bus/buscontroller.h"
#include "dextra/bus/stsparser.h"

#include <QByteArray>

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

namespace dextra::detail {

/**
 * One transaction at a time on the wire: a request through the safety gate, then the replies
 * walked strictly forward (a frame from an ID out of order is noise), with the timeout, the
 * stall tolerance, the late-reply grace and the drain of late bytes that BusOptions describe;
 * the feedback's plausibility checks; and a count of every fault.
 */
class Transactor
{
public:
    Transactor(Transport &transport, const BusOptions &options, SafetyGate &gate);

    Transport &transport() { return m_transport; }
    const Transport &transport() const { return m_transport; }

    /// Through the gate onto the wire (no reply awaited); a refusal is counted.
    Status send(const QByteArray &packet);
    /// Sends `packet` and collects one reply per `ids` entry (in order), each with
    /// `dataLength` data bytes. Missing replies are nullopt. Error only on a link failure or a
    /// refusal. `probe`: silent IDs are a scan's expected answer, counted as scanSilent.
    Result<std::vector<std::optional<sts::Packet>>> exchange(const QByteArray &packet, const std::vector<int> &ids,
                                                            int dataLength, double timeout, bool probe = false);
    /// exchange() with retries for one unicast reply.
    Result<sts::Packet> request(const QByteArray &packet, int id, int dataLength, double timeout = 0);
    /// One SYNC_READ, waiting what this bus's replies take (the adaptive timeout); an item per
    /// ID in request order, `ok` only for an intact and plausible frame.
    Result<std::vector<SyncReadItem>> syncRead(int address, int length, const std::vector<int> &ids);
    /// Range and (on a noisy bus) agreement checks of feedback registers in a reply.
    bool acceptFeedback(int id, int address, const QByteArray &data);
    /// A reply with impossible content (e.g. position > 4095): counted, and the bus is noisy.
    void noteImplausible();

    void rememberId(int id);
    /// IDs first…last forgotten: a scan finds what answers there now.
    void forgetIds(int first, int last);
    const std::vector<int> &knownIds() const { return m_known; }
    bool linkLost() const { return m_linkLost; }

    BusCounters &counters();
    void resetCounters();

private:
    void drain();
    Status linkError(const Error &e);
    /// After the timeout of exchange(): is a missing reply more likely late than lost?
    bool lateReplyLikely(const std::vector<int> &ids, const std::vector<std::optional<sts::Packet>> &results,
                         bool damaged);
    /// Seconds `bytes` take on the wire at the link's baud rate (1 Mbaud when it is unknown).
    double wireTime(int bytes) const;
    /// Rejected frames, garbage, echo mismatches and frames from IDs not asked so far: any
    /// growth is noise on the line.
    std::uint64_t damageCount() const;
    bool noisy() const { return m_transport.now() < m_noisyUntil; }
    void noteNoise() { m_noisyUntil = m_transport.now() + m_options.noiseMemory; }

    Transport &m_transport;
    const BusOptions &m_options;
    SafetyGate &m_gate;
    sts::PacketParser m_parser;
    std::vector<int> m_known;
    std::map<int, bool> m_answeredLast; ///< per ID: did it answer the last transaction that asked it
    FeedbackCheck m_feedback;
    double m_noisyUntil = -1;
    double m_graceBudget = -1;   ///< s of unrewarded grace still allowed (−1: full)
    double m_graceBudgetTime = 0;
    /// Per number of servos sync-read: smoothed turnaround (reply time beyond the wire time)
    /// and its mean deviation, s (adaptiveTimeout).
    struct Turnaround
    {
        double smoothed = 0;
        double deviation = 0;
    };
    std::map<std::size_t, Turnaround> m_turnaround;
    int m_lastReplyBytes = 0; ///< bytes the last exchange received in its wait
    BusCounters m_counters;
    bool m_linkLost = false;
};

} // namespace dextra::detail
