// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/bus/stsparser.h"

#include "dextra/bus/stsprotocol.h"

namespace dextra::sts {

void PacketParser::feed(const QByteArray &bytes)
{
    m_counters.bytes += std::uint64_t(bytes.size());
    qsizetype i = 0;
    // Echo cancel runs before framing: the adapter returns our own bytes first.
    while (echoPending() && i < bytes.size()) {
        if (bytes[i] == m_echo[m_echoPos]) {
            ++m_echoPos;
            ++i;
            if (!echoPending())
                m_counters.echoBytes += std::uint64_t(m_echo.size());
        } else {
            // Not our echo after all: the bytes matched so far may start a reply.
            m_counters.echoMismatch += std::uint64_t(m_echo.size());
            m_buffer.append(m_echo.left(m_echoPos));
            m_echo.clear();
            m_echoPos = 0;
        }
    }
    if (i < bytes.size())
        m_buffer.append(bytes.constData() + i, bytes.size() - i);
}

void PacketParser::clear()
{
    m_counters.garbageBytes += std::uint64_t(buffered());
    m_buffer.clear();
    m_pos = 0;
    m_echo.clear();
    m_echoPos = 0;
}

void PacketParser::compact()
{
    if (m_pos > 4096 || m_pos == m_buffer.size()) {
        m_buffer.remove(0, m_pos);
        m_pos = 0;
    }
}

std::optional<Packet> PacketParser::next(bool lastFrame)
{
    const auto byteAt = [this](qsizetype i) { return std::uint8_t(m_buffer[m_pos + i]); };
    for (;;) {
        const qsizetype avail = m_buffer.size() - m_pos;
        // Find the header.
        qsizetype skip = 0;
        while (skip + 1 < avail && !(byteAt(skip) == 0xFF && byteAt(skip + 1) == 0xFF))
            ++skip;
        if (skip + 1 >= avail) {
            // Keep a trailing FF: it may be the first half of a header.
            const qsizetype keep = (avail > 0 && byteAt(avail - 1) == 0xFF) ? 1 : 0;
            m_counters.garbageBytes += std::uint64_t(avail - keep);
            m_pos += avail - keep;
            compact();
            return std::nullopt;
        }
        m_counters.garbageBytes += std::uint64_t(skip);
        m_pos += skip;
        if (m_buffer.size() - m_pos < 5)
            return std::nullopt; // FF FF ID LEN CODE needed before any decision
        const std::uint8_t id = byteAt(2);
        const int len = byteAt(3);
        const std::uint8_t code = byteAt(4);
        const bool badId = id > kMaxId && !(m_mode == Mode::Instruction && id == kBroadcastId);
        if (badId || len < 2 || len > kMaxLengthByte || (m_mode == Mode::Status && code > 0x7F)) {
            ++m_counters.badHeader;
            ++m_pos; // advance one byte and search again
            continue;
        }
        if (m_expectedLen > 0 && len != m_expectedLen) {
            ++m_counters.badLength;
            ++m_pos;
            continue;
        }
        const qsizetype total = len + 4;
        if (m_buffer.size() - m_pos < total)
            return std::nullopt;
        const auto *raw = reinterpret_cast<const std::uint8_t *>(m_buffer.constData() + m_pos);
        if (checksum(raw + 2, std::size_t(total - 3)) != raw[total - 1]) {
            ++m_counters.badChecksum;
            ++m_pos;
            continue;
        }
        // Lost bytes inside this frame shift it onto the next one: its tail (and with it the
        // checksum) is then the next frame's header FF FF <ID> <LEN>. A header starting inside
        // the frame's data or checksum, completed by the bytes after it, rejects the frame;
        // while the bytes after it are still missing, the frame waits for them.
        if (m_mode == Mode::Status) {
            const qsizetype avail2 = m_buffer.size() - m_pos;
            bool undecided = false;
            bool overlaps = false;
            for (qsizetype j = 5; j < total && !overlaps; ++j) {
                // 0 no header here, 1 a header, 2 not enough bytes to tell
                const auto headerAt = [&](qsizetype k) {
                    for (int n = 0; n < 4; ++n) {
                        if (k + n >= avail2)
                            return 2;
                        const std::uint8_t b = byteAt(k + n);
                        const bool fits = n < 2 ? b == 0xFF
                                          : n == 2 ? b <= kMaxId
                                                   : (m_expectedLen > 0 ? b == m_expectedLen : b >= 2 && b <= kMaxLengthByte);
                        if (!fits)
                            return 0;
                    }
                    return 1;
                };
                const int h = headerAt(j);
                overlaps = h == 1;
                undecided = undecided || h == 2;
            }
            if (overlaps) {
                ++m_counters.overlap;
                ++m_pos;
                continue;
            }
            if (undecided && !lastFrame)
                return std::nullopt;
        }
        Packet p;
        p.id = id;
        p.code = code;
        p.params = m_buffer.mid(m_pos + 5, len - 2);
        m_pos += total;
        ++m_counters.packets;
        compact();
        return p;
    }
}

} // namespace dextra::sts
