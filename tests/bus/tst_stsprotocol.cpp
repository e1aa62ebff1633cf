// SPDX-License-Identifier: GPL-3.0-or-later
// Byte-exact packets of docs/protocol.md §8 (Feetech manual and SDK framing).
#include "dextra/bus/controltable.h"
#include "dextra/bus/stsprotocol.h"
#include "testutil.h"

#include <gtest/gtest.h>

using namespace dextra::sts;

#define EXPECT_BYTES(actual, expected) EXPECT_EQ(spaced(actual), spaced(hex(expected)))

TEST(StsProtocol, ManualVectors)
{
    EXPECT_BYTES(pingPacket(1), "FF FF 01 02 01 FB");
    EXPECT_BYTES(statusPacket(1, 0), "FF FF 01 02 00 FC");
    EXPECT_BYTES(readPacket(1, 0x38, 2), "FF FF 01 04 02 38 02 BE");
    EXPECT_BYTES(statusPacket(1, 0, word(1304)), "FF FF 01 04 00 18 05 DD");
    EXPECT_BYTES(writePacket(kBroadcastId, 5, QByteArray(1, 1)), "FF FF FE 04 03 05 01 F4");
    const QByteArray posTimeSpeed = word(2048) + word(0) + word(1000);
    EXPECT_BYTES(writePacket(1, 0x2A, posTimeSpeed), "FF FF 01 09 03 2A 00 08 00 00 E8 03 D5");
    EXPECT_BYTES(regWritePacket(1, 0x2A, posTimeSpeed), "FF FF 01 09 04 2A 00 08 00 00 E8 03 D4");
    EXPECT_BYTES(regWritePacket(2, 0x2A, posTimeSpeed), "FF FF 02 09 04 2A 00 08 00 00 E8 03 D3");
    EXPECT_BYTES(regWritePacket(10, 0x2A, posTimeSpeed), "FF FF 0A 09 04 2A 00 08 00 00 E8 03 CB");
    for (int id = 3; id <= 9; ++id) // IDs 3–9: D2…CC
        EXPECT_EQ(std::uint8_t(regWritePacket(std::uint8_t(id), 0x2A, posTimeSpeed).back()), 0xD2 - (id - 3));
    EXPECT_BYTES(actionPacket(), "FF FF FE 02 05 FA");
    EXPECT_BYTES(syncWritePacket(0x2A, 6, {{1, posTimeSpeed}, {2, posTimeSpeed}, {3, posTimeSpeed}, {4, posTimeSpeed}}),
                 "FF FF FE 20 83 2A 06 01 00 08 00 00 E8 03 02 00 08 00 00 E8 03 03 00 08 00 00 E8 03 04 00 08 00 00 E8 03 58");
    EXPECT_BYTES(recoveryPacket(1), "FF FF 01 02 06 F6");
    EXPECT_BYTES(recoveryPacket(0), "FF FF 00 02 06 F7");
}

TEST(StsProtocol, SdkVectors)
{
    EXPECT_BYTES(pingPacket(2), "FF FF 02 02 01 FA");
    EXPECT_BYTES(readPacket(1, 3, 2), "FF FF 01 04 02 03 02 F3");
    EXPECT_BYTES(readPacket(1, 56, 15), "FF FF 01 04 02 38 0F B1");
    EXPECT_BYTES(syncReadPacket(56, 2, {1, 2}), "FF FF FE 06 82 38 02 01 02 3C");
    EXPECT_BYTES(syncReadPacket(56, 4, {1, 2}), "FF FF FE 06 82 38 04 01 02 3A");
    EXPECT_BYTES(syncReadPacket(56, 15, {1, 2}), "FF FF FE 06 82 38 0F 01 02 2F");
    EXPECT_BYTES(statusPacket(1, 0, word(2048)), "FF FF 01 04 00 00 08 F2");
    EXPECT_BYTES(statusPacket(2, 0, word(1024)), "FF FF 02 04 00 00 04 F5");
    EXPECT_BYTES(writePacket(1, 40, QByteArray(1, 1)), "FF FF 01 04 03 28 01 CE");
    EXPECT_BYTES(writePacket(1, 40, QByteArray(1, 0)), "FF FF 01 04 03 28 00 CF");
    EXPECT_BYTES(writePacket(1, 40, QByteArray(1, char(128))), "FF FF 01 04 03 28 80 4F");
    EXPECT_BYTES(writePacket(1, 55, QByteArray(1, 0)), "FF FF 01 04 03 37 00 C0");
    EXPECT_BYTES(writePacket(1, 55, QByteArray(1, 1)), "FF FF 01 04 03 37 01 BF");
    EXPECT_BYTES(writePacket(1, 5, QByteArray(1, 2)), "FF FF 01 04 03 05 02 F0");
    EXPECT_BYTES(writePacket(2, 55, QByteArray(1, 1)), "FF FF 02 04 03 37 01 BE");
    EXPECT_BYTES(writePacket(1, 7, QByteArray(1, 0)), "FF FF 01 04 03 07 00 F0");
    EXPECT_BYTES(writePacket(1, 41, *posExRecord(2048, 1000, 50)), "FF FF 01 0A 03 29 32 00 08 00 00 E8 03 A3");
    EXPECT_BYTES(writePacket(1, 41, *posExRecord(4095, 2400, 50)), "FF FF 01 0A 03 29 32 FF 0F 00 00 60 09 1F");
    EXPECT_BYTES(writePacket(1, 41, *posExRecord(-100, 0, 0)), "FF FF 01 0A 03 29 00 64 80 00 00 00 00 E4");
    EXPECT_BYTES(syncWritePacket(41, 7, {{1, *posExRecord(2048, 1000, 50)}, {2, *posExRecord(1024, 1000, 50)}}),
                 "FF FF FE 14 83 29 07 01 32 00 08 00 00 E8 03 02 32 00 04 00 00 E8 03 F1");
    EXPECT_BYTES(writePacket(1, 31, word(*encodeSignMagnitude(-1022, kOffsetSignBit))), "FF FF 01 05 03 1F FE 0B CE");
    EXPECT_BYTES(writePacket(1, 9, word(0) + word(4095)), "FF FF 01 07 03 09 00 00 FF 0F DD");
    EXPECT_BYTES(regWritePacket(1, 42, word(2048)), "FF FF 01 05 04 2A 00 08 C3");
    EXPECT_BYTES(posExRecord(1000, 500, 30).value(), "1E E8 03 00 00 F4 01");
}

TEST(StsProtocol, SignMagnitudeEncodings)
{
    EXPECT_EQ(encodeSignMagnitude(-100, 15), 0x8064);
    EXPECT_EQ(encodeSignMagnitude(-1022, 11), 0x0BFE);
    EXPECT_EQ(decodeSignMagnitude(0x0410, kLoadSignBit), -16);
    EXPECT_EQ(decodeSignMagnitude(0x0BFE, kOffsetSignBit), -1022);
    EXPECT_EQ(decodeSignMagnitude(0x8064, 15), -100);
    EXPECT_EQ(spaced(word(2048)), "00 08");
    EXPECT_EQ(spaced(word(0x1234)), "34 12");
    EXPECT_EQ(wordAt(hex("0A 19"), 0), kSt3025Model);
    EXPECT_EQ(wordAt(hex("09 03"), 0), 777);
    // Magnitudes that do not fit are refused, not wrapped.
    EXPECT_FALSE(encodeSignMagnitude(2048, kOffsetSignBit));
    EXPECT_FALSE(encodeSignMagnitude(-1024, kLoadSignBit));
    EXPECT_TRUE(encodeSignMagnitude(2047, kOffsetSignBit));
    EXPECT_FALSE(posExRecord(40000, 0, 0));
    EXPECT_FALSE(posExRecord(100, 0, 255));
    for (int v = -32767; v <= 32767; v += 97)
        EXPECT_EQ(decodeSignMagnitude(*encodeSignMagnitude(v, 15), 15), v);
}

TEST(StsProtocol, SyncWriteRefusesRaggedRecords)
{
    EXPECT_TRUE(syncWritePacket(41, 7, {{1, QByteArray(6, 0)}}).isEmpty());
    EXPECT_TRUE(syncWritePacket(41, 7, {}).size() == 8);
}

TEST(StsProtocol, WireTime)
{
    // docs/protocol.md §7.1: a 2-servo position SYNC_READ is 10 request bytes + 2 × 8 reply bytes.
    EXPECT_DOUBLE_EQ(wireTimeMicros(10), 100.0);
    EXPECT_DOUBLE_EQ(wireTimeMicros(16), 160.0);
    EXPECT_DOUBLE_EQ(wireTimeMicros(1, 115200), 10 * 1e6 / 115200);
}

TEST(ControlTable, NamedRegisters)
{
    const Register *goal = findRegister(RegGoalPosition);
    ASSERT_TRUE(goal);
    EXPECT_STREQ(goal->name, "goal_position");
    EXPECT_EQ(goal->size, 2);
    EXPECT_EQ(goal->area, Area::Ram);
    EXPECT_EQ(goal->signBit, 15);
    const Register *offset = findRegister(QStringLiteral("position_offset"));
    ASSERT_TRUE(offset);
    EXPECT_EQ(offset->address, 31);
    EXPECT_EQ(offset->area, Area::Eeprom);
    EXPECT_EQ(offset->encode(-1022), 0x0BFE);
    EXPECT_FALSE(findRegister(RegPresentPosition)->writable());
    EXPECT_FALSE(findRegister(2));
    // Every register is inside the table and none overlap.
    int end = 0;
    for (const Register &r : controlTable()) {
        EXPECT_GE(r.address, end) << r.name;
        end = r.address + r.size;
        EXPECT_EQ(r.area == Area::Eeprom, r.address < kEepromEnd) << r.name;
        EXPECT_TRUE(r.inRange(r.defaultValue)) << r.name;
    }
    EXPECT_LE(end, kTableSize);
}

TEST(ControlTable, CheckWriteNamesFieldValueAndRange)
{
    const auto message = checkWrite(*findRegister(RegId), 254);
    ASSERT_TRUE(message);
    EXPECT_EQ(message->toStdString(), "id (5): 254 outside 0…253");
    EXPECT_TRUE(checkWrite(*findRegister(RegPresentPosition), 0)->contains(QStringLiteral("read-only")));
    EXPECT_FALSE(checkWrite(*findRegister(RegTorqueEnable), 128));
}

TEST(ControlTable, BaudIndexUsesFeetechColumn)
{
    EXPECT_EQ(baudForIndex(0), 1000000);
    EXPECT_EQ(baudForIndex(5), 76800);
    EXPECT_EQ(baudForIndex(7), 38400);
    EXPECT_EQ(baudForIndex(8), 0);
    EXPECT_EQ(indexForBaud(115200), 4);
}

TEST(ControlTable, DecodesFeedbackBlock)
{
    // position 2048, speed −100, load −16, 12.3 V, 31 °C, status 0x20, moving, current 50
    const QByteArray block = hex("00 08 64 80 10 04 7B 1F 00 20 01 00 00 32 00");
    const auto f = decodeFeedback(block);
    ASSERT_TRUE(f);
    EXPECT_EQ(f->position, 2048);
    EXPECT_EQ(f->speed, -100);
    EXPECT_EQ(f->load, -16);
    EXPECT_DOUBLE_EQ(f->voltage, 12.3);
    EXPECT_EQ(f->temperature, 31);
    EXPECT_EQ(f->status, 0x20);
    EXPECT_TRUE(f->moving);
    EXPECT_EQ(f->current, 50);
    EXPECT_FALSE(decodeFeedback(block.left(14)));
    EXPECT_EQ(statusBitsText(0x24).toStdString(), "overheat, overload");
}
