// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/bus/busmonitor.h"

#include "dextra/bus/controltable.h"
#include "dextra/bus/stsprotocol.h"

#include <QCoreApplication>
#include <QFile>
#include <QStringList>

#include <algorithm>
#include <cctype>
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

QString hexBytes(const QByteArray &bytes)
{
    return QString::fromLatin1(bytes.toHex(' ').toUpper());
}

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
        if (m_capture->write(captureLine(frame) + '\n') < 0)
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
    auto file = std::make_unique<QFile>(path);
    if (!file->open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text))
        return Error{QCoreApplication::translate("dextra", "%1: cannot write the capture (%2)").arg(path, file->errorString())};
    file->write(QByteArray(kCaptureHeader) + "\n# time_us dir id code verdict rtt_us source bytes\n");
    const std::lock_guard lock(m_mutex);
    m_capture = std::move(file);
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

QByteArray captureLine(const BusFrame &frame)
{
    // Joined, not QString::arg()-chained: a field's own text may hold "%1".
    const QStringList fields{
        QString::number(std::llround(frame.time * 1e6)),
        frame.direction == BusFrame::Direction::Request ? QStringLiteral("tx") : QStringLiteral("rx"),
        frame.id >= 0 ? QString::number(frame.id) : QStringLiteral("-"),
        frame.code >= 0 ? QString::number(frame.code) : QStringLiteral("-"),
        frame.verdict == BusFrame::Verdict::Ok ? QStringLiteral("ok") : frame.reason,
        frame.roundTrip >= 0 ? QString::number(std::llround(frame.roundTrip * 1e6)) : QStringLiteral("-"),
        frame.source.isEmpty() ? QStringLiteral("-") : QString(frame.source).replace(QLatin1Char(' '), QLatin1Char('_')),
        hexBytes(frame.raw)};
    return fields.join(QLatin1Char(' ')).toLatin1();
}

Result<std::vector<CapturedFrame>> readCapture(QIODevice &in, const QString &name)
{
    const auto tr = [](const char *text) { return QCoreApplication::translate("dextra", text); };
    // Times up to 10^13 µs (116 days of a transport's clock) survive µs → s → µs exactly.
    constexpr qlonglong kMaxMicros = 10'000'000'000'000LL;
    if (in.readLine().trimmed() != QByteArray(BusMonitor::kCaptureHeader))
        return Error{tr("%1: not a bus capture (the first line must be \"%2\")").arg(name, QLatin1String(BusMonitor::kCaptureHeader))};
    std::vector<CapturedFrame> frames;
    double lastRequest = -1;
    for (int number = 2; !in.atEnd(); ++number) {
        const QByteArray line = in.readLine().trimmed();
        if (line.isEmpty() || line.startsWith('#'))
            continue;
        const QList<QByteArray> f = line.split(' ');
        if (f.size() < 8)
            return Error{tr("%1 line %2: %3 fields, expected time_us dir id code verdict rtt_us source and the bytes")
                             .arg(name).arg(number).arg(f.size())};
        const auto field = [&](int i) { return QString::fromLatin1(f[i]); };
        if (const auto empty = std::find(f.begin(), f.end(), QByteArray()); empty != f.end())
            return Error{tr("%1 line %2: field %3 is empty (the fields are separated by one space)")
                             .arg(name).arg(number).arg(empty - f.begin() + 1)};
        // A number in [0, max], or −1 for "-" where the field may be unknown.
        const auto number_ = [&](int i, qlonglong max, bool dashAllowed) -> std::optional<qlonglong> {
            if (dashAllowed && f[i] == "-")
                return -1;
            bool ok = false;
            const qlonglong v = f[i].toLongLong(&ok);
            if (!ok || v < 0 || v > max)
                return std::nullopt;
            return v;
        };
        CapturedFrame c;
        c.line = number;
        BusFrame &frame = c.frame;
        const auto time = number_(0, kMaxMicros, false);
        if (!time)
            return Error{tr("%1 line %2: time_us '%3' is not a time in µs from 0 to %4").arg(name).arg(number).arg(field(0)).arg(kMaxMicros)};
        frame.time = double(*time) * 1e-6;
        if (f[1] != "tx" && f[1] != "rx")
            return Error{tr("%1 line %2: dir '%3' is neither tx nor rx").arg(name).arg(number).arg(field(1))};
        frame.direction = f[1] == "tx" ? BusFrame::Direction::Request : BusFrame::Direction::Reply;
        const auto id = number_(2, 255, true);
        if (!id)
            return Error{tr("%1 line %2: id '%3' is neither '-' nor 0…255").arg(name).arg(number).arg(field(2))};
        frame.id = int(*id);
        const auto code = number_(3, 255, true);
        if (!code)
            return Error{tr("%1 line %2: code '%3' is neither '-' nor 0…255").arg(name).arg(number).arg(field(3))};
        frame.code = int(*code);
        if (f[4] == "ok") {
            frame.verdict = BusFrame::Verdict::Ok;
        } else {
            frame.verdict = BusFrame::Verdict::Rejected;
            frame.reason = field(4);
        }
        const auto rtt = number_(5, kMaxMicros, true);
        if (!rtt)
            return Error{tr("%1 line %2: rtt_us '%3' is neither '-' nor a time in µs from 0 to %4").arg(name).arg(number).arg(field(5)).arg(kMaxMicros)};
        frame.roundTrip = *rtt < 0 ? -1.0 : double(*rtt) * 1e-6;
        frame.source = f[6] == "-" ? QString() : field(6);
        for (qsizetype i = 7; i < f.size(); ++i) {
            const QByteArray b = QByteArray::fromHex(f[i]);
            if (f[i].size() != 2 || b.size() != 1 || !std::isxdigit(uchar(f[i][0])) || !std::isxdigit(uchar(f[i][1])))
                return Error{tr("%1 line %2: byte '%3' is not two hex digits").arg(name).arg(number).arg(field(int(i)))};
            frame.raw += b;
        }
        if (frame.direction == BusFrame::Direction::Request) {
            if (frame.time < lastRequest)
                return Error{tr("%1 line %2: time_us %3 is before the previous request's").arg(name).arg(number).arg(field(0))};
            lastRequest = frame.time;
        }
        frames.push_back(std::move(c));
    }
    return frames;
}

} // namespace dextra
