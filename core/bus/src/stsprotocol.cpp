// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/bus/stsprotocol.h"

#include <QStringList>

#include <cstdlib>

namespace dextra::sts {

QString statusBitsText(std::uint8_t status)
{
    QStringList words;
    if (status & StatusVoltage)
        words << QStringLiteral("input voltage");
    if (status & StatusAngleSensor)
        words << QStringLiteral("angle sensor");
    if (status & StatusOverheat)
        words << QStringLiteral("overheat");
    if (status & StatusOverCurrent)
        words << QStringLiteral("over-current");
    if (status & StatusUnknown4)
        words << QStringLiteral("bit 4 (unverified)");
    if (status & StatusOverload)
        words << QStringLiteral("overload");
    if (status & 0xC0)
        words << QStringLiteral("bits 0x%1 (unknown)").arg(status & 0xC0, 2, 16, QLatin1Char('0'));
    return words.join(QStringLiteral(", "));
}

std::uint8_t checksum(const std::uint8_t *data, std::size_t size)
{
    unsigned sum = 0;
    for (std::size_t i = 0; i < size; ++i)
        sum += data[i];
    return std::uint8_t(~sum & 0xFF);
}

std::uint8_t checksum(const QByteArray &bytes)
{
    return checksum(reinterpret_cast<const std::uint8_t *>(bytes.constData()), std::size_t(bytes.size()));
}

QByteArray frame(std::uint8_t id, std::uint8_t code, const QByteArray &params)
{
    QByteArray out;
    out.reserve(params.size() + 6);
    out.append(char(0xFF));
    out.append(char(0xFF));
    out.append(char(id));
    out.append(char(params.size() + 2));
    out.append(char(code));
    out.append(params);
    out.append(char(checksum(out.mid(2))));
    return out;
}

QByteArray pingPacket(std::uint8_t id)
{
    return frame(id, std::uint8_t(Instruction::Ping), {});
}

QByteArray readPacket(std::uint8_t id, std::uint8_t address, std::uint8_t length)
{
    QByteArray p;
    p.append(char(address));
    p.append(char(length));
    return frame(id, std::uint8_t(Instruction::Read), p);
}

QByteArray writePacket(std::uint8_t id, std::uint8_t address, const QByteArray &data)
{
    return frame(id, std::uint8_t(Instruction::Write), QByteArray(1, char(address)) + data);
}

QByteArray regWritePacket(std::uint8_t id, std::uint8_t address, const QByteArray &data)
{
    return frame(id, std::uint8_t(Instruction::RegWrite), QByteArray(1, char(address)) + data);
}

QByteArray actionPacket(std::uint8_t id)
{
    return frame(id, std::uint8_t(Instruction::Action), {});
}

QByteArray recoveryPacket(std::uint8_t id)
{
    return frame(id, std::uint8_t(Instruction::Recovery), {});
}

QByteArray syncReadPacket(std::uint8_t address, std::uint8_t length, const std::vector<std::uint8_t> &ids)
{
    QByteArray p;
    p.append(char(address));
    p.append(char(length));
    for (std::uint8_t id : ids)
        p.append(char(id));
    return frame(kBroadcastId, std::uint8_t(Instruction::SyncRead), p);
}

QByteArray syncWritePacket(std::uint8_t address, std::uint8_t length,
                           const std::vector<std::pair<std::uint8_t, QByteArray>> &records)
{
    QByteArray p;
    p.append(char(address));
    p.append(char(length));
    for (const auto &[id, data] : records) {
        if (data.size() != length)
            return {};
        p.append(char(id));
        p.append(data);
    }
    if (p.size() + 2 > kMaxLengthByte)
        return {};
    return frame(kBroadcastId, std::uint8_t(Instruction::SyncWrite), p);
}

QByteArray statusPacket(std::uint8_t id, std::uint8_t status, const QByteArray &data)
{
    return frame(id, status, data);
}

QByteArray word(std::uint16_t value)
{
    QByteArray out(2, Qt::Uninitialized);
    out[0] = char(value & 0xFF);
    out[1] = char(value >> 8);
    return out;
}

std::uint16_t wordAt(const QByteArray &data, int offset)
{
    if (offset < 0 || offset + 1 >= data.size())
        return 0;
    return std::uint16_t(std::uint8_t(data[offset]) | (std::uint8_t(data[offset + 1]) << 8));
}

std::optional<std::uint16_t> encodeSignMagnitude(int value, int signBit)
{
    const int magnitude = std::abs(value);
    if (signBit < 1 || signBit > 15 || magnitude >= (1 << signBit))
        return std::nullopt;
    return std::uint16_t(magnitude | (value < 0 ? (1 << signBit) : 0));
}

int decodeSignMagnitude(std::uint16_t raw, int signBit)
{
    const int magnitude = raw & ((1 << signBit) - 1);
    return (raw & (1 << signBit)) ? -magnitude : magnitude;
}

std::optional<QByteArray> posExRecord(int position, int speed, int acceleration)
{
    const auto pos = encodeSignMagnitude(position, kPositionSignBit);
    if (!pos || speed < 0 || speed > 32767 || acceleration < 0 || acceleration > 254)
        return std::nullopt;
    QByteArray r;
    r.append(char(acceleration));
    r.append(word(*pos));
    r.append(word(0));
    r.append(word(std::uint16_t(speed)));
    return r;
}

} // namespace dextra::sts
