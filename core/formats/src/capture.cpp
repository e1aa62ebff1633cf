// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/formats/capture.h"

#include <QCoreApplication>
#include <QFile>
#include <QIODevice>
#include <QStringList>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>

namespace dextra {

QString hexBytes(const QByteArray &bytes)
{
    return QString::fromLatin1(bytes.toHex(' ').toUpper());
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
    if (in.readLine().trimmed() != QByteArray(kCaptureHeader))
        return Error{tr("%1: not a bus capture (the first line must be \"%2\")").arg(name, QLatin1String(kCaptureHeader))};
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

CaptureWriter::CaptureWriter() = default;
CaptureWriter::~CaptureWriter() = default;

Status CaptureWriter::open(const QString &path)
{
    auto file = std::make_unique<QFile>(path);
    if (!file->open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text))
        return Error{QCoreApplication::translate("dextra", "%1: cannot write the capture (%2)").arg(path, file->errorString())};
    file->write(QByteArray(kCaptureHeader) + "\n# time_us dir id code verdict rtt_us source bytes\n");
    m_file = std::move(file);
    return Ok{};
}

Status CaptureWriter::write(const BusFrame &frame)
{
    if (!m_file)
        return Error{QCoreApplication::translate("dextra", "the capture is not open")};
    if (m_file->write(captureLine(frame) + '\n') < 0)
        return Error{QCoreApplication::translate("dextra", "%1: write failed (%2)").arg(m_file->fileName(), m_file->errorString())};
    return Ok{};
}

void CaptureWriter::close()
{
    if (m_file)
        m_file->close();
    m_file.reset();
}

bool CaptureWriter::isOpen() const
{
    return m_file != nullptr;
}

} // namespace dextra
