// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QString>

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

/**
 * The Feetech SMS/STS serial-bus protocol (docs/protocol.md §2–3): packet
 * framing, checksum, little-endian words and the sign-magnitude encodings. Pure functions,
 * no I/O, no Qt event loop. Every packet builder returns the complete frame (header to
 * checksum) ready to be written to the bus.
 */
namespace dextra::sts {

constexpr std::uint8_t kBroadcastId = 0xFE;
constexpr std::uint8_t kMaxId = 0xFD;      ///< 253: the highest unicast ID
constexpr int kMaxLengthByte = 250;        ///< LEN above this is never valid (SDK rxPacket)
constexpr int kHeaderSize = 4;             ///< FF FF ID LEN
constexpr int kBitsPerByte = 10;           ///< 8N1 framing
constexpr int kDefaultBaud = 1000000;

enum class Instruction : std::uint8_t {
    Ping = 0x01,
    Read = 0x02,
    Write = 0x03,
    RegWrite = 0x04,
    Action = 0x05,
    Recovery = 0x06, ///< the manual's RESET: registers 6–39 to factory values (ID kept)
    SyncRead = 0x82,
    SyncWrite = 0x83,
};

/// Bits of the status byte of every reply (docs/protocol.md §2.6) and of register 65.
enum StatusBit : std::uint8_t {
    StatusVoltage = 0x01,
    StatusAngleSensor = 0x02,
    StatusOverheat = 0x04,
    StatusOverCurrent = 0x08,
    StatusUnknown4 = 0x10, ///< "angle" in the memory table; meaning unverified
    StatusOverload = 0x20,
};

/// Words such as "overload, overheat" for the set bits of a status byte ("" for 0).
QString statusBitsText(std::uint8_t status);

/// ~(sum of the bytes) & 0xFF over ID … last parameter.
std::uint8_t checksum(const std::uint8_t *data, std::size_t size);
std::uint8_t checksum(const QByteArray &bytesAfterHeader);

/// Generic frame: FF FF id (params+2) code params… chk. `code` is an instruction or, for a
/// reply, the status byte.
QByteArray frame(std::uint8_t id, std::uint8_t code, const QByteArray &params);

QByteArray pingPacket(std::uint8_t id);
QByteArray readPacket(std::uint8_t id, std::uint8_t address, std::uint8_t length);
QByteArray writePacket(std::uint8_t id, std::uint8_t address, const QByteArray &data);
QByteArray regWritePacket(std::uint8_t id, std::uint8_t address, const QByteArray &data);
QByteArray actionPacket(std::uint8_t id = kBroadcastId);
QByteArray recoveryPacket(std::uint8_t id);
/// SYNC_READ to broadcast: FF FF FE (n+4) 82 addr len id1…idn chk.
QByteArray syncReadPacket(std::uint8_t address, std::uint8_t length, const std::vector<std::uint8_t> &ids);
/// SYNC_WRITE to broadcast; every record's data must be `length` bytes (else empty result).
QByteArray syncWritePacket(std::uint8_t address, std::uint8_t length,
                           const std::vector<std::pair<std::uint8_t, QByteArray>> &records);
/// A status packet as a servo sends it (the simulator and the tests use it).
QByteArray statusPacket(std::uint8_t id, std::uint8_t status, const QByteArray &data = {});

/// Bytes on the wire for `bytes` at `baud` (10 bits per byte), in microseconds.
constexpr double wireTimeMicros(int bytes, int baud = kDefaultBaud)
{
    return bytes * kBitsPerByte * 1e6 / baud;
}

// ---- value encodings -------------------------------------------------------------------

/// Little-endian 16-bit word (STS/SMS byte order).
QByteArray word(std::uint16_t value);
std::uint16_t wordAt(const QByteArray &data, int offset);

/**
 * Sign-magnitude: bit `signBit` is the direction, the lower bits the magnitude. Returns
 * nullopt when |value| ≥ 2^signBit (it does not fit; the caller reports it).
 */
std::optional<std::uint16_t> encodeSignMagnitude(int value, int signBit);
int decodeSignMagnitude(std::uint16_t raw, int signBit);

constexpr int kPositionSignBit = 15;
constexpr int kSpeedSignBit = 15;
constexpr int kLoadSignBit = 10;
constexpr int kOffsetSignBit = 11;
constexpr int kCurrentSignBit = 15;
constexpr double kCurrentAmpsPerCount = 0.0065; ///< present current (69) and protection current (28): 6.5 mA a count
constexpr int kPwmSignBit = 10; ///< goal time (44) in PWM mode; UNCERTAIN in the sources, bit 10 as in S5

/// The 7-byte WritePosEx record at address 41: ACC, goal (bit 15), time 0, speed.
/// nullopt when a field does not fit (|position| > 32767, speed > 32767).
std::optional<QByteArray> posExRecord(int position, int speed, int acceleration);

} // namespace dextra::sts
