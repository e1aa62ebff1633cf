// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>

#include <cstdint>
#include <optional>

namespace dextra::sts {

/// One complete, checksum-verified frame.
struct Packet
{
    std::uint8_t id = 0;
    std::uint8_t code = 0; ///< status byte (reply) or instruction (request)
    QByteArray params;     ///< data (reply) or parameters (request)

    bool operator==(const Packet &) const = default;
};

/// What the parser threw away, by cause. All counters only grow (until reset()).
struct ParserCounters
{
    std::uint64_t bytes = 0;          ///< bytes fed
    std::uint64_t packets = 0;        ///< good frames returned
    std::uint64_t garbageBytes = 0;   ///< bytes skipped while looking for FF FF
    std::uint64_t badHeader = 0;      ///< FF FF followed by an impossible ID/LEN/status
    std::uint64_t badChecksum = 0;
    std::uint64_t badLength = 0;      ///< LEN differs from the expected reply length
    /// A checksum-valid frame whose last bytes are the header of the frame after it: a byte
    /// inside it was lost and it borrowed the next frame's FF as its checksum.
    std::uint64_t overlap = 0;
    std::uint64_t echoBytes = 0;      ///< own transmission removed (echo cancel)
    std::uint64_t echoMismatch = 0;   ///< expected echo bytes that did not match

    std::uint64_t rejected() const { return badHeader + badChecksum + badLength + overlap; }
};

/**
 * Incremental frame parser for a byte stream that may hold garbage, frames split over many
 * reads or several frames in one read (docs/protocol.md §2.8). Feed bytes with
 * feed(), take frames with next() until it returns nullopt. After any rejected frame it
 * advances one byte, so a corrupt LEN cannot swallow the good frames after it. A frame that
 * overlaps the header of the next one (its last one or two bytes followed by FF <ID>) is
 * rejected (Mode::Status): an 8-bit checksum passes 1 in 256 such shifted frames.
 *
 * Mode::Status rejects a status byte > 0x7F (never valid); Mode::Instruction accepts any
 * instruction code (the simulator parses host requests with it).
 * Not thread-safe; one parser per stream.
 */
class PacketParser
{
public:
    enum class Mode { Status, Instruction };
    explicit PacketParser(Mode mode = Mode::Status) : m_mode(mode) {}

    void feed(const QByteArray &bytes);
    void feed(const char *data, int size) { feed(QByteArray::fromRawData(data, size)); }
    /// The next complete frame. In Mode::Status a frame whose data or checksum could start
    /// another frame's header (FF FF <ID> <LEN>) is held until the bytes after it tell; pass `lastFrame` when no further frame is expected on the line (the last reply
    /// of a transaction), so such a frame is not held for bytes that will never come.
    std::optional<Packet> next(bool lastFrame = false);

    /// Reject frames whose LEN byte is not `lenByte` (0 = accept any). Set it to the
    /// expected reply length before a transaction: a corrupted LEN is then caught at once
    /// instead of waiting for bytes that belong to the next frame.
    void setExpectedLengthByte(int lenByte) { m_expectedLen = lenByte; }

    /// Echo cancel for adapters that echo what they send: the next bytes received are
    /// expected to be exactly `sent`, and are dropped (a mismatch is counted and the
    /// remaining expectation abandoned).
    void expectEcho(const QByteArray &sent) { m_echo = sent; m_echoPos = 0; }
    bool echoPending() const { return m_echoPos < m_echo.size(); }

    /// Drops buffered bytes (after a timeout); counted as garbage.
    void clear();
    int buffered() const { return int(m_buffer.size() - m_pos); }

    const ParserCounters &counters() const { return m_counters; }
    void resetCounters() { m_counters = {}; }

private:
    void compact();

    Mode m_mode;
    QByteArray m_buffer;
    qsizetype m_pos = 0;
    int m_expectedLen = 0;
    QByteArray m_echo;
    qsizetype m_echoPos = 0;
    ParserCounters m_counters;
};

} // namespace dextra::sts
