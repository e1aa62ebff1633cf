// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/bus/stsparser.h"
#include "dextra/bus/stsprotocol.h"
#include "testutil.h"

#include <gtest/gtest.h>

#include <random>

using namespace dextra::sts;

namespace {

std::vector<Packet> drain(PacketParser &p)
{
    std::vector<Packet> out;
    while (auto packet = p.next())
        out.push_back(*packet);
    return out;
}

const QByteArray kA = hex("FF FF 01 04 00 00 08 F2"); // ID 1, position 2048
const QByteArray kB = hex("FF FF 02 04 00 00 04 F5"); // ID 2, position 1024
const QByteArray kC = hex("FF FF 01 02 00 FC");       // ack

} // namespace

TEST(PacketParser, DecodesOneReply)
{
    PacketParser p;
    p.feed(kA);
    const auto packets = drain(p);
    ASSERT_EQ(packets.size(), 1u);
    EXPECT_EQ(packets[0].id, 1);
    EXPECT_EQ(packets[0].code, 0);
    EXPECT_EQ(wordAt(packets[0].params, 0), 2048);
    EXPECT_EQ(p.counters().packets, 1u);
    EXPECT_EQ(p.counters().rejected(), 0u);
}

TEST(PacketParser, EverySplitOfMergedPacketsGivesTheSamePackets)
{
    const QByteArray stream = kA + kB + kC;
    // Every way of cutting the stream into two and three pieces.
    for (int i = 0; i <= stream.size(); ++i) {
        for (int j = i; j <= stream.size(); ++j) {
            PacketParser p;
            std::vector<Packet> got;
            for (const QByteArray &piece : {stream.left(i), stream.mid(i, j - i), stream.mid(j)}) {
                p.feed(piece);
                for (const Packet &pk : drain(p))
                    got.push_back(pk);
            }
            ASSERT_EQ(got.size(), 3u) << "cut at " << i << "," << j;
            EXPECT_EQ(got[0].id, 1);
            EXPECT_EQ(got[1].id, 2);
            EXPECT_EQ(got[2].params.size(), 0);
            EXPECT_EQ(p.counters().rejected(), 0u);
        }
    }
    // Byte by byte.
    PacketParser p;
    int count = 0;
    for (char c : stream) {
        p.feed(&c, 1);
        count += int(drain(p).size());
    }
    EXPECT_EQ(count, 3);
}

TEST(PacketParser, SkipsGarbageAndCountsIt)
{
    PacketParser p;
    p.feed(hex("00 13 FF 37") + kA + hex("FF 00 FF") + kB);
    const auto packets = drain(p);
    ASSERT_EQ(packets.size(), 2u);
    EXPECT_EQ(packets[1].id, 2);
    EXPECT_EQ(p.counters().garbageBytes, 6u);
    EXPECT_EQ(p.counters().badHeader, 1u); // FF FF FF 02: the first FF is dropped as a bad header
}

TEST(PacketParser, TripleFFIsAHeaderPlusOne)
{
    PacketParser p;
    p.feed(QByteArray(1, char(0xFF)) + kA);
    ASSERT_EQ(drain(p).size(), 1u);
    EXPECT_EQ(p.counters().badHeader, 1u); // FF FF FF: ID 0xFF impossible, advance one byte
}

TEST(PacketParser, BadChecksumIsReportedAndTheNextPacketSurvives)
{
    QByteArray bad = kA;
    bad[5] = char(bad[5] ^ 0x01);
    PacketParser p;
    p.feed(bad + kB);
    const auto packets = drain(p);
    ASSERT_EQ(packets.size(), 1u);
    EXPECT_EQ(packets[0].id, 2);
    EXPECT_EQ(p.counters().badChecksum, 1u);
}

TEST(PacketParser, CorruptLengthDoesNotSwallowTheNextPacket)
{
    QByteArray bad = kA;
    bad[3] = char(200); // LEN 200: would wait for 204 bytes
    PacketParser p;
    p.setExpectedLengthByte(4);
    p.feed(bad + kB);
    const auto packets = drain(p);
    ASSERT_EQ(packets.size(), 1u);
    EXPECT_EQ(packets[0].id, 2);
    EXPECT_EQ(p.counters().badLength, 1u);
}

TEST(PacketParser, StatusAbove0x7FAndImpossibleIdsAreRejected)
{
    PacketParser p;
    p.feed(frame(1, 0x80, {}) + frame(0xFE, 0, {}) + kC);
    const auto packets = drain(p);
    ASSERT_EQ(packets.size(), 1u);
    // 0x80 status, ID 0xFE, and the FE frame's checksum FF followed by FF FF 01 (ID 0xFF).
    EXPECT_EQ(p.counters().badHeader, 3u);
    PacketParser requests(PacketParser::Mode::Instruction);
    requests.feed(syncReadPacket(56, 2, {1, 2}));
    const auto r = drain(requests);
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0].id, kBroadcastId);
    EXPECT_EQ(r[0].code, 0x82);
}

TEST(PacketParser, EchoCancelDropsOwnBytes)
{
    const QByteArray request = syncReadPacket(56, 2, {1, 2});
    PacketParser p;
    p.expectEcho(request);
    p.feed(request.left(3));
    p.feed(request.mid(3) + kA.left(4));
    p.feed(kA.mid(4) + kB);
    EXPECT_EQ(drain(p).size(), 2u);
    EXPECT_EQ(p.counters().echoBytes, std::uint64_t(request.size()));
    EXPECT_EQ(p.counters().echoMismatch, 0u);
    // Without an echo the expectation is abandoned and counted; the reply still parses.
    PacketParser q;
    q.expectEcho(request);
    q.feed(kA);
    EXPECT_EQ(drain(q).size(), 1u);
    EXPECT_EQ(q.counters().echoMismatch, std::uint64_t(request.size()));
}

TEST(PacketParser, RandomGarbageNeverCrashesAndValidPacketsStillComeThrough)
{
    std::mt19937 rng(42);
    std::uniform_int_distribution<int> byte(0, 255);
    std::uniform_int_distribution<int> len(0, 40);
    PacketParser p;
    int sent = 0;
    int received = 0;
    int falseFrames = 0;
    for (int round = 0; round < 20000; ++round) {
        QByteArray chunk;
        const int n = len(rng);
        for (int i = 0; i < n; ++i)
            chunk.append(char(byte(rng) % 3 == 0 ? 0xFF : byte(rng)));
        p.feed(chunk);
        for (const Packet &pk : drain(p)) {
            if (pk == Packet{1, 0, hex("00 08")})
                ++received; // a reply that waited behind a fake header
            else
                ++falseFrames;
        }
        // A good reply after the garbage: the parser resynchronises (maybe after a
        // checksum-valid accident inside the garbage).
        p.feed(kA);
        ++sent;
        for (const Packet &pk : drain(p))
            if (pk == Packet{1, 0, hex("00 08")})
                ++received;
    }
    // The garbage may hide a reply when its tail mimics a header with a long LEN; it
    // must be rare, and accidental frames from garbage are bounded by the 1/256 checksum.
    EXPECT_GT(received, sent * 95 / 100);
    EXPECT_LE(received, sent);
    EXPECT_LT(falseFrames, sent / 100);
    EXPECT_GT(p.counters().rejected(), 1000u);
    EXPECT_GT(p.counters().garbageBytes, 100000u);
}

TEST(PacketParser, ClearDropsPartialFrame)
{
    PacketParser p;
    p.feed(kA.left(5));
    EXPECT_FALSE(p.next());
    p.clear();
    EXPECT_EQ(p.buffered(), 0);
    p.feed(kB);
    ASSERT_TRUE(p.next());
}

TEST(PacketParser, AFrameThatLostAByteAndBorrowsTheNextHeaderIsRejected)
{
    // Servo 1's frame lost its checksum byte; its data happens to sum so that the next
    // frame's first FF is a valid checksum (~(01+04+00+89+72) = FF). The parser must not take
    // it, and must still find servo 2's frame that starts at that FF.
    const QByteArray next = statusPacket(2, 0, hex("8C 07"));
    const QByteArray shifted = hex("FF FF 01 04 00 89 72") + next;
    PacketParser p;
    p.setExpectedLengthByte(4);
    p.feed(shifted);
    const auto packets = drain(p);
    ASSERT_EQ(packets.size(), 1u);
    EXPECT_EQ(packets[0].id, 2);
    EXPECT_EQ(packets[0].params, hex("8C 07"));
    EXPECT_EQ(p.counters().overlap, 1u);
}

TEST(PacketParser, ARealFrameEndingInFfIsTakenBeforeAndAtTheEndOfTheStream)
{
    const QByteArray first = statusPacket(1, 0, hex("89 72")); // its checksum is FF
    ASSERT_EQ(std::uint8_t(first.back()), 0xFF);
    const QByteArray second = statusPacket(2, 0, hex("8C 07"));
    PacketParser p;
    p.setExpectedLengthByte(4);
    p.feed(first + second);
    const auto both = drain(p);
    ASSERT_EQ(both.size(), 2u);
    EXPECT_EQ(both[0].id, 1);
    EXPECT_EQ(both[1].id, 2);
    // Alone, it waits for the bytes after it, unless no further frame is expected.
    PacketParser q;
    q.setExpectedLengthByte(4);
    q.feed(first);
    EXPECT_FALSE(q.next());
    const auto last = q.next(true);
    ASSERT_TRUE(last);
    EXPECT_EQ(last->params, hex("89 72"));
    EXPECT_EQ(q.counters().overlap, 0u);
}
