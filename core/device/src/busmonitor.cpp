// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/device/busmonitor.h"

#include "dextra/device/controltable.h"
#include "dextra/device/stsprotocol.h"

#include <QCoreApplication>
#include <QFile>
#include <QStringList>

#include <cmath>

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

QString hex(const QByteArray &bytes)
{
    return QString::fromLatin1(bytes.toHex(' ').toUpper());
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
        // One line per frame: time_us dir id code verdict rtt_us source bytes…
        const QString line = QStringLiteral("%1 %2 %3 %4 %5 %6 %7 %8\n")
                                 .arg(std::llround(frame.time * 1e6))
                                 .arg(frame.direction == BusFrame::Direction::Request ? QStringLiteral("tx") : QStringLiteral("rx"))
                                 .arg(frame.id >= 0 ? QString::number(frame.id) : QStringLiteral("-"))
                                 .arg(frame.code >= 0 ? QString::number(frame.code) : QStringLiteral("-"))
                                 .arg(frame.verdict == BusFrame::Verdict::Ok ? QStringLiteral("ok") : frame.reason)
                                 .arg(frame.roundTrip >= 0 ? QString::number(std::llround(frame.roundTrip * 1e6)) : QStringLiteral("-"))
                                 .arg(frame.source.isEmpty() ? QStringLiteral("-") : QString(frame.source).replace(QLatin1Char(' '), QLatin1Char('_')))
                                 .arg(hex(frame.raw));
        if (m_capture->write(line.toLatin1()) < 0)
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
    m_parser.feed(bytes);
    takeReplies(time);
}

std::vector<BusFrame> BusMonitor::framesAfter(std::uint64_t sequence) const
{
    const std::lock_guard lock(m_mutex);
    std::vector<BusFrame> out;
    for (const BusFrame &f : m_ring)
        if (f.sequence > sequence)
            out.push_back(f);
    return out;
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

namespace {

/// The longest capture a replay simulates: an hour of bus time takes about ten seconds.
constexpr double kMaxReplaySpan = 3600.0;

struct CapturedRequest
{
    int line = 0;
    double time = 0;
    QByteArray request;
    std::vector<QByteArray> replies; ///< the whole frames captured after it
};

} // namespace

Result<CaptureReplay> replayCapture(const QString &path)
{
    const auto tr = [](const char *text) { return QCoreApplication::translate("dextra", text); };
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text))
        return Error{tr("%1: cannot read (%2)").arg(path, file.errorString())};
    if (file.readLine().trimmed() != QByteArray(BusMonitor::kCaptureHeader))
        return Error{tr("%1: not a bus capture (the first line must be \"%2\")").arg(path, QLatin1String(BusMonitor::kCaptureHeader))};
    std::vector<CapturedRequest> requests;
    for (int number = 2; !file.atEnd(); ++number) {
        const QByteArray line = file.readLine().trimmed();
        if (line.isEmpty() || line.startsWith('#'))
            continue;
        const QList<QByteArray> f = line.split(' ');
        if (f.size() < 8)
            return Error{tr("%1 line %2: %3 fields, expected time_us dir id code verdict rtt_us source and the bytes")
                             .arg(path).arg(number).arg(f.size())};
        bool ok = false;
        const double time = f[0].toLongLong(&ok) * 1e-6;
        if (!ok || time < 0)
            return Error{tr("%1 line %2: time_us '%3' is not a time").arg(path).arg(number).arg(QString::fromLatin1(f[0]))};
        if (f[1] != "tx" && f[1] != "rx")
            return Error{tr("%1 line %2: dir '%3' is neither tx nor rx").arg(path).arg(number).arg(QString::fromLatin1(f[1]))};
        QByteArray bytes;
        for (qsizetype i = 7; i < f.size(); ++i) {
            const QByteArray b = QByteArray::fromHex(f[i]);
            if (f[i].size() != 2 || b.size() != 1)
                return Error{tr("%1 line %2: byte '%3' is not two hex digits").arg(path).arg(number).arg(QString::fromLatin1(f[i]))};
            bytes += b;
        }
        if (f[1] == "tx") {
            // The replay simulates every second between the requests (at a few hundred times
            // real time), so a capture spanning days would hang it; and time never runs back.
            if (!requests.empty() && time < requests.back().time)
                return Error{tr("%1 line %2: time_us %3 is before the previous request's").arg(path).arg(number).arg(QString::fromLatin1(f[0]))};
            if (!requests.empty() && time - requests.front().time > kMaxReplaySpan)
                return Error{tr("%1 line %2: time_us %3 is %4 s after the first request, more than the %5 s a replay covers")
                                 .arg(path).arg(number).arg(QString::fromLatin1(f[0]))
                                 .arg(time - requests.front().time, 0, 'f', 0).arg(kMaxReplaySpan, 0, 'f', 0)};
            requests.push_back({number, time, bytes, {}});
        } else if (f[4] == "ok" && !requests.empty()) {
            requests.back().replies.push_back(bytes);
        }
    }
    SimTransport sim(sim::HandConfig::builtHand(), SimTransport::Clock::Virtual);
    if (Status s = sim.open(); !s)
        return s.error();
    CaptureReplay out;
    const double start = requests.empty() ? 0 : requests.front().time;
    for (const CapturedRequest &r : requests) {
        sim.waitUntil(r.time - start);
        if (Status s = sim.write(r.request); !s)
            return s.error();
        ++out.requests;
        // Its replies: whole frames until as many as captured came, or 20 ms of silence
        // (1 ms when none was captured, so a broadcast does not delay the next request).
        sts::PacketParser parser(sts::PacketParser::Mode::Status);
        std::vector<QByteArray> replies;
        const std::size_t expected = r.replies.size();
        while (true) {
            auto bytes = sim.read(expected > 0 ? 0.02 : 0.001);
            if (!bytes)
                return bytes.error();
            if (bytes->isEmpty())
                break;
            parser.feed(*bytes);
            while (auto p = parser.next(replies.size() + 1 >= expected))
                replies.push_back(sts::frame(p->id, p->code, p->params));
            if (expected > 0 && replies.size() >= expected)
                break;
        }
        if (replies == r.replies) {
            ++out.matched;
        } else if (out.mismatches.size() < 20) {
            QStringList got, want;
            for (const QByteArray &b : replies)
                got << hex(b);
            for (const QByteArray &b : r.replies)
                want << hex(b);
            out.mismatches << tr("line %1 (%2): captured [%3], simulator [%4]")
                                  .arg(r.line)
                                  .arg(hex(r.request), want.join(QStringLiteral(" | ")),
                                       got.join(QStringLiteral(" | ")));
        }
    }
    return out;
}

MonitoredTransport::MonitoredTransport(std::unique_ptr<Transport> inner)
    : m_inner(std::move(inner))
{
}

Status MonitoredTransport::write(const QByteArray &bytes)
{
    if (m_monitor)
        m_monitor->sent(m_inner->now(), bytes);
    return m_inner->write(bytes);
}

Result<QByteArray> MonitoredTransport::read(double timeout)
{
    auto r = m_inner->read(timeout);
    if (m_monitor && r && !r->isEmpty())
        m_monitor->received(m_inner->now(), *r);
    return r;
}

} // namespace dextra
