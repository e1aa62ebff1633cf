// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/bus/flexinput.h"

#include <QList>

#include <cmath>

namespace dextra {

std::optional<FlexLine> parseFlexLine(const QByteArray &raw, const FlexLineFormat &f)
{
    QByteArray line = raw.trimmed();
    if (line.isEmpty())
        return std::nullopt;
    for (char &c : line)
        if (c == ';' || c == '\t' || c == ' ')
            c = ',';
    QList<QByteArray> fields = line.split(',');
    fields.removeAll(QByteArray());
    const auto fieldAt = [&fields](int column) -> std::optional<double> {
        if (column < 0 || column >= fields.size())
            return std::nullopt;
        bool ok = false;
        const double v = fields[column].toDouble(&ok);
        if (!ok || !std::isfinite(v))
            return std::nullopt;
        return v;
    };
    FlexLine out;
    if (f.timeColumn >= 0) {
        const auto t = fieldAt(f.timeColumn);
        if (!t)
            return std::nullopt;
        out.hasTime = true;
        out.deviceTime = *t * f.timeScale;
    }
    bool any = false;
    for (int i = 0; i < 2; ++i) {
        if (f.valueColumns[i] < 0)
            continue;
        const auto v = fieldAt(f.valueColumns[i]);
        if (!v)
            return std::nullopt;
        out.mv[i] = *v * f.valueScale + f.valueOffset;
        any = true;
    }
    // A finite field can still overflow once scaled (1e308 × 4.89 mV): that is no reading.
    if (!any || !std::isfinite(out.deviceTime) || !std::isfinite(out.mv[0]) || !std::isfinite(out.mv[1]))
        return std::nullopt;
    return out;
}

FlexSerialInput::FlexSerialInput(std::unique_ptr<Transport> transport, FlexLineFormat format)
    : m_transport(std::move(transport))
    , m_format(format)
{
}

Status FlexSerialInput::open()
{
    return m_transport->open();
}

std::vector<FlexSample> FlexSerialInput::poll(const Transport *clock)
{
    std::vector<FlexSample> out;
    auto bytes = m_transport->read(0);
    if (!bytes)
        return out;
    m_partial += *bytes;
    const double arrival = m_transport->now();
    if (clock)
        m_clockShift = clock->now() - arrival;
    qsizetype start = 0;
    for (;;) {
        const qsizetype end = m_partial.indexOf('\n', start);
        if (end < 0)
            break;
        const QByteArray line = m_partial.mid(start, end - start);
        start = end + 1;
        if (line.trimmed().isEmpty())
            continue;
        ++m_lines;
        const auto parsed = parseFlexLine(line, m_format);
        if (!parsed) {
            ++m_badLines;
            m_lastBadLine = line.trimmed().left(80);
            continue;
        }
        FlexSample s;
        if (parsed->hasTime) {
            double device = parsed->deviceTime + m_wrap;
            // micros() is 32-bit: it wraps after 4294.967296 s.
            if (m_lastDevice >= 0 && device < m_lastDevice - 1.0) {
                m_wrap += 4294967296.0 * m_format.timeScale;
                device += 4294967296.0 * m_format.timeScale;
            }
            m_lastDevice = device;
            const double offset = arrival - device;
            if (!m_haveOffset || offset < m_offset) {
                m_offset = offset;
                m_haveOffset = true;
            }
            s.time = device + m_offset;
        } else {
            s.time = arrival;
        }
        s.time += m_clockShift;
        s.mv[0] = parsed->mv[0];
        s.mv[1] = parsed->mv[1];
        out.push_back(s);
    }
    m_partial.remove(0, start);
    if (m_partial.size() > 4096) { // no newline in 4 KB: not a line stream
        ++m_badLines;
        m_lastBadLine = m_partial.left(80);
        m_partial.clear();
    }
    return out;
}

} // namespace dextra
