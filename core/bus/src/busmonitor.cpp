// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/bus/busmonitor.h"

#include "dextra/bus/controltable.h"
#include "dextra/bus/stsprotocol.h"

#include <QCoreApplication>
#include <QStringList>

#include <algorithm>
#include <cmath>
#include <optional>

namespace dextra {

namespace {

/// "goal_position=2300 goal_time=0" for the registers in `data` from `address` on.
QString decodeSpan(int address, const QByteArray &data)
{
    QStringList parts;
    for (int i = 0; i < data.size();) {
        const sts::Register *reg = sts::findRegister(address + i);
        if (reg && i + reg->size <= data.size()) {
            const std::uint16_t raw = reg->size == 2 ? sts::wordAt(data, i) : std::uint8_t(data[i]);
            parts << QStringLiteral("%1=%2").arg(QLatin1String(reg->name)).arg(reg->decode(raw));
            i += reg->size;
        } else {
            parts << QStringLiteral("[%1]=0x%2").arg(address + i).arg(std::uint8_t(data[i]), 2, 16, QLatin1Char('0'));
            ++i;
        }
    }
    return parts.join(QLatin1Char(' '));
}

QString registerName(int address)
{
    const sts::Register *reg = sts::findRegister(address);
    return reg ? QLatin1String(reg->name) : QStringLiteral("[%1]").arg(address);
}

/// The parameters of a whole frame (after FF FF ID LEN CODE, before the checksum).
QByteArray paramsOf(const QByteArray &raw)
{
    return raw.size() >= 6 ? raw.mid(5, raw.size() - 6) : QByteArray();
}

/// A whole frame the parser found, as the monitor lists it (decoding is left to the caller,
/// since a reply is read against its request).
BusFrame parsedFrame(double time, BusFrame::Direction direction, const sts::Packet &packet, const QString &source)
{
    BusFrame f;
    f.time = time;
    f.direction = direction;
    f.id = packet.id;
    f.code = packet.code;
    f.raw = sts::frame(packet.id, packet.code, packet.params);
    f.source = source;
    return f;
}

} // namespace

QString instructionName(int code)
{
    switch (sts::Instruction(code)) {
    case sts::Instruction::Ping: return QStringLiteral("PING");
    case sts::Instruction::Read: return QStringLiteral("READ");
    case sts::Instruction::Write: return QStringLiteral("WRITE");
    case sts::Instruction::RegWrite: return QStringLiteral("REG_WRITE");
    case sts::Instruction::Action: return QStringLiteral("ACTION");
    case sts::Instruction::Recovery: return QStringLiteral("RECOVERY");
    case sts::Instruction::SyncRead: return QStringLiteral("SYNC_READ");
    case sts::Instruction::SyncWrite: return QStringLiteral("SYNC_WRITE");
    }
    return QStringLiteral("0x%1").arg(code, 2, 16, QLatin1Char('0'));
}

QString decodeFrame(const BusFrame &frame, const QByteArray &request)
{
    if (frame.verdict != BusFrame::Verdict::Ok)
        return QCoreApplication::translate("dextra", "rejected (%1)").arg(frame.reason);
    const QByteArray p = paramsOf(frame.raw);
    if (frame.direction == BusFrame::Direction::Reply) {
        QString text = QStringLiteral("status 0x%1").arg(frame.code, 2, 16, QLatin1Char('0'));
        if (const QString bits = sts::statusBitsText(std::uint8_t(frame.code)); !bits.isEmpty())
            text += QStringLiteral(" (%1)").arg(bits);
        const QByteArray q = paramsOf(request);
        const int asked = request.size() > 4 ? std::uint8_t(request[4]) : -1;
        if (!p.isEmpty() && !q.isEmpty() && (asked == int(sts::Instruction::Read) || asked == int(sts::Instruction::SyncRead)))
            text += QLatin1Char(' ') + decodeSpan(std::uint8_t(q[0]), p);
        return text;
    }
    const QString name = instructionName(frame.code);
    switch (sts::Instruction(frame.code)) {
    case sts::Instruction::Read:
        if (p.size() >= 2)
            return QStringLiteral("%1 %2 ×%3").arg(name, registerName(std::uint8_t(p[0]))).arg(std::uint8_t(p[1]));
        break;
    case sts::Instruction::Write:
    case sts::Instruction::RegWrite:
        if (p.size() >= 2)
            return QStringLiteral("%1 %2").arg(name, decodeSpan(std::uint8_t(p[0]), p.mid(1)));
        break;
    case sts::Instruction::SyncRead:
        if (p.size() >= 2) {
            QStringList ids;
            for (int i = 2; i < p.size(); ++i)
                ids << QString::number(std::uint8_t(p[i]));
            return QStringLiteral("%1 %2 ×%3 from %4")
                .arg(name, registerName(std::uint8_t(p[0])))
                .arg(std::uint8_t(p[1]))
                .arg(ids.join(QStringLiteral(", ")));
        }
        break;
    case sts::Instruction::SyncWrite:
        if (p.size() >= 2) {
            const int address = std::uint8_t(p[0]);
            const int length = std::uint8_t(p[1]);
            QStringList records;
            for (int i = 2; length > 0 && i + 1 + length <= p.size(); i += 1 + length)
                records << QStringLiteral("%1: %2").arg(std::uint8_t(p[i])).arg(decodeSpan(address, p.mid(i + 1, length)));
            return QStringLiteral("%1 %2").arg(name, records.join(QStringLiteral("; ")));
        }
        break;
    default:
        break;
    }
    return name;
}

BusMonitor::BusMonitor(std::size_t capacity)
    : m_capacity(std::max<std::size_t>(1, capacity))
{
}

BusMonitor::~BusMonitor()
{
    stopCapture();
}

void BusMonitor::setSource(const QString &source)
{
    m_source = source;
}

void BusMonitor::add(BusFrame frame)
{
    const std::lock_guard lock(m_mutex);
    frame.sequence = ++m_seen;
    if (m_capture) {
        if (!m_capture->write(frame))
            m_capture.reset(); // a full disk ends the capture, not the bus
    }
    m_ring.push_back(std::move(frame));
    while (m_ring.size() > m_capacity) {
        m_ring.pop_front();
        ++m_dropped;
    }
}

void BusMonitor::flushRejected(double time)
{
    const sts::ParserCounters &c = m_parser.counters();
    QStringList why;
    if (c.badChecksum > m_counted.badChecksum)
        why << QStringLiteral("checksum");
    if (c.badHeader > m_counted.badHeader)
        why << QStringLiteral("header");
    if (c.badLength > m_counted.badLength)
        why << QStringLiteral("length");
    if (c.overlap > m_counted.overlap)
        why << QStringLiteral("overlap");
    if (c.echoMismatch > m_counted.echoMismatch)
        why << QStringLiteral("echo");
    m_counted = c;
    if (m_pending.isEmpty())
        return;
    BusFrame f;
    f.time = time;
    f.direction = BusFrame::Direction::Reply;
    f.raw = m_pending;
    f.verdict = BusFrame::Verdict::Rejected;
    f.reason = why.isEmpty() ? QStringLiteral("garbage") : why.join(QLatin1Char(','));
    f.source = m_lastSource;
    f.decoded = decodeFrame(f);
    m_pending.clear();
    add(std::move(f));
}

void BusMonitor::takeReplies(double time, bool lastFrame)
{
    while (auto packet = m_parser.next(lastFrame)) {
        BusFrame f = parsedFrame(time, BusFrame::Direction::Reply, *packet, m_lastSource);
        f.roundTrip = m_lastRequest.isEmpty() ? -1 : time - m_lastRequestTime;
        f.decoded = decodeFrame(f, m_lastRequest);
        // Whatever came before this frame was thrown away by the parser.
        const qsizetype at = m_pending.indexOf(f.raw);
        if (at > 0) {
            const QByteArray whole = m_pending;
            m_pending = whole.left(at);
            flushRejected(time);
            m_pending = whole.mid(at + f.raw.size());
        } else if (at == 0) {
            m_pending.remove(0, f.raw.size());
        }
        m_counted = m_parser.counters();
        add(std::move(f));
    }
}

void BusMonitor::sent(double time, const QByteArray &bytes)
{
    // A new transaction: what is left of the last one's replies is final.
    takeReplies(m_lastReceived, true);
    m_parser.clear();
    flushRejected(m_lastReceived);
    m_counted = m_parser.counters();
    if (m_echoCancel)
        m_parser.expectEcho(bytes);
    sts::PacketParser requests(sts::PacketParser::Mode::Instruction);
    requests.feed(bytes);
    while (auto packet = requests.next(true)) {
        BusFrame f = parsedFrame(time, BusFrame::Direction::Request, *packet, m_source);
        f.decoded = decodeFrame(f);
        m_lastRequest = f.raw;
        add(std::move(f));
    }
    m_lastRequestTime = time;
    m_lastSource = m_source;
}

void BusMonitor::received(double time, const QByteArray &bytes)
{
    m_lastReceived = time;
    m_pending += bytes;
    const std::uint64_t echoed = m_parser.counters().echoBytes;
    m_parser.feed(bytes);
    // The parser counts an echo once it is whole: those first bytes were our own request.
    m_pending.remove(0, qsizetype(m_parser.counters().echoBytes - echoed));
    takeReplies(time);
}

std::vector<BusFrame> BusMonitor::framesAfter(std::uint64_t sequence) const
{
    // The ring's sequences are consecutive: the new frames start at a known index, so the bus
    // thread, which adds every frame under this lock, waits for the copy of the new ones only.
    const std::lock_guard lock(m_mutex);
    if (m_ring.empty() || m_ring.back().sequence <= sequence)
        return {};
    const std::uint64_t first = m_ring.front().sequence;
    const std::size_t from = sequence < first ? 0 : std::size_t(sequence - first + 1);
    return std::vector<BusFrame>(m_ring.begin() + std::ptrdiff_t(from), m_ring.end());
}

std::uint64_t BusMonitor::seen() const
{
    const std::lock_guard lock(m_mutex);
    return m_seen;
}

std::uint64_t BusMonitor::dropped() const
{
    const std::lock_guard lock(m_mutex);
    return m_dropped;
}

Status BusMonitor::startCapture(const QString &path)
{
    auto writer = std::make_unique<CaptureWriter>();
    if (Status s = writer->open(path); !s)
        return s;
    const std::lock_guard lock(m_mutex);
    m_capture = std::move(writer);
    return Ok{};
}

void BusMonitor::stopCapture()
{
    const std::lock_guard lock(m_mutex);
    if (m_capture)
        m_capture->close();
    m_capture.reset();
}

bool FrameFilter::accepts(const BusFrame &f)
{
    if (f.direction == BusFrame::Direction::Request)
        m_requestShown = instruction < 0 || f.code == instruction;
    if (!m_requestShown)
        return false;
    if (id >= 0 && f.id != id)
        return false;
    if (errorsOnly)
        return f.verdict == BusFrame::Verdict::Rejected || (f.direction == BusFrame::Direction::Reply && f.code > 0);
    return true;
}

} // namespace dextra
