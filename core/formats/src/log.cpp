// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/formats/log.h"

#include "dextra/common/parallel.h"
#include "dextra/formats/csv.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QRegularExpression>
#include <QSet>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

namespace dextra {

// The writer.

QByteArray logColumnLine(const std::vector<int> &ids, LogBlock block)
{
    QByteArray h = "time_s";
    for (int id : ids) {
        const QByteArray p = "id" + QByteArray::number(id) + '_';
        h += ',' + p + "ok," + p + "position," + p + "theta_rad";
        if (block != LogBlock::Position)
            h += ',' + p + "speed," + p + "load";
        if (block == LogBlock::Full)
            h += ',' + p + "voltage," + p + "temperature," + p + "status";
    }
    h += ",flex_time_s,flex1_mv,flex2_mv,event\n";
    return h;
}

QByteArray logRowLine(const LogRow &row, LogBlock block)
{
    QByteArray line = csv::fixed(row.time, 6);
    for (const ServoSample &s : row.servos) {
        line += ',' + QByteArray(s.ok ? "1" : "0");
        if (s.ok) {
            line += ',' + QByteArray::number(s.position) + ',' + csv::fixed(s.theta, 6);
            if (block != LogBlock::Position)
                line += ',' + QByteArray::number(s.speed) + ',' + QByteArray::number(s.load);
            if (block == LogBlock::Full)
                line += ',' + csv::fixed(s.voltage, 1) + ',' + QByteArray::number(s.temperature) + ','
                        + QByteArray::number(s.status);
        } else {
            line += ",,";
            if (block != LogBlock::Position)
                line += ",,";
            if (block == LogBlock::Full)
                line += ",,,";
        }
    }
    if (row.hasFlex)
        line += ',' + csv::fixed(row.flexTime, 6) + ',' + csv::fixed(row.flexMv[0], 1) + ',' + csv::fixed(row.flexMv[1], 1);
    else
        line += ",,,";
    QString event = row.event;
    event.replace(QLatin1Char(','), QLatin1Char(';')).replace(QLatin1Char('\n'), QLatin1Char(' '));
    line += ',' + event.toUtf8() + '\n';
    return line;
}

double asLogged(double value, int decimals)
{
    return std::isfinite(value) ? QByteArray::number(value, 'f', decimals).toDouble() : value;
}

LogWriter::~LogWriter()
{
    flush();
}

Status LogWriter::open(const QString &path, const LogHeader &header)
{
    m_file.setFileName(path);
    if (!m_file.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text))
        return Error{QCoreApplication::translate("dextra", "%1: cannot write: %2").arg(path, m_file.errorString())};
    m_block = header.block;
    QByteArray h = kLogMagic + QByteArray::number(kLogVersion) + '\n';
    h += "# started_utc: " + QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs).toUtf8() + '\n';
    h += "# transport: " + header.transport.toUtf8() + '\n';
    h += "# rate_hz: " + QByteArray::number(header.rate) + '\n';
    h += "# scheduling: " + header.scheduling.toUtf8() + '\n';
    h += "# units: time_s s since start (monotonic, time the servos sampled); position steps (0-4095); "
         "theta_rad lever angle from the calibration; speed steps/s; load 0.1 % duty (signed); voltage V; "
         "temperature degC; flex mV; ok 1 = frame intact, 0 = lost (fields empty)\n";
    for (const LogCalibration &c : header.calibrations) {
        const MotorCalibration &cal = c.calibration;
        h += "# calibration id=" + QByteArray::number(cal.id) + (c.isDefault ? " (default)" : "") + " step_ref="
             + QByteArray::number(cal.stepRef) + " theta_ref=" + QByteArray::number(cal.thetaRef, 'f', 6)
             + " direction=" + QByteArray::number(cal.direction) + " min_step=" + QByteArray::number(cal.minStep)
             + " max_step=" + QByteArray::number(cal.maxStep) + '\n';
    }
    h += "# design: " + (header.designJson.isEmpty() ? QByteArray("none") : header.designJson) + '\n';
    h += logColumnLine(header.ids, header.block);
    m_pending = h;
    flush();
    if (m_file.error() != QFileDevice::NoError)
        return Error{QCoreApplication::translate("dextra", "%1: write failed: %2").arg(path, m_file.errorString())};
    return Ok{};
}

void LogWriter::append(const LogRow &row)
{
    if (m_file.isOpen())
        m_pending += logRowLine(row, m_block);
}

void LogWriter::flush()
{
    if (!m_file.isOpen() || m_pending.isEmpty())
        return;
    m_file.write(m_pending);
    m_file.flush();
    m_pending.clear();
}

void LogWriter::close(const QString &stopReason, const LogTotals &t)
{
    if (!m_file.isOpen())
        return;
    if (!stopReason.isEmpty())
        m_pending += "# stopped: " + stopReason.toUtf8().replace('\n', ' ') + '\n';
    m_pending += "# summary: rows=" + QByteArray::number(t.rows) + " lost=" + QByteArray::number(t.lost)
                 + " late_ticks=" + QByteArray::number(t.lateTicks) + " caught_up_ticks="
                 + QByteArray::number(t.caughtUpTicks) + " timeouts=" + QByteArray::number(t.timeouts)
                 + " stalls=" + QByteArray::number(t.stalls) + " late_replies=" + QByteArray::number(t.lateReplies)
                 + " bad_checksum=" + QByteArray::number(t.badChecksum) + " implausible="
                 + QByteArray::number(t.implausible) + " unconfirmed=" + QByteArray::number(t.unconfirmed) + '\n';
    flush();
    m_file.close();
}

// The reader.

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

QString tr(const char *text)
{
    return QCoreApplication::translate("dextra", text);
}

/// A line of the file shown in a message: printable, short.
QString shown(QByteArrayView line)
{
    QString s = QString::fromUtf8(line.first(std::min<qsizetype>(line.size(), 60)));
    for (QChar &c : s)
        if (!c.isPrint())
            c = QChar(0xFFFD);
    return line.size() > 60 ? s + QStringLiteral("…") : s;
}

struct LineCursor
{
    const char *p;
    const char *end;
    std::size_t number = 0;
    bool lastHadNewline = true;

    bool atEnd() const { return p >= end; }
    QByteArrayView next()
    {
        const char *eol = static_cast<const char *>(std::memchr(p, '\n', std::size_t(end - p)));
        const char *stop = eol ? eol : end;
        QByteArrayView line(p, stop - p);
        lastHadNewline = eol != nullptr;
        p = eol ? eol + 1 : end;
        ++number;
        if (line.endsWith('\r'))
            line.chop(1);
        return line;
    }
};

/// "key=value key=value …" after a prefix, e.g. the calibration and summary lines.
QMap<QString, QString> keyValues(QByteArrayView text)
{
    QMap<QString, QString> map;
    const QList<QByteArray> words = text.toByteArray().split(' ');
    for (const QByteArray &w : words) {
        const qsizetype eq = w.indexOf('=');
        if (eq > 0)
            map.insert(QString::fromUtf8(w.left(eq)), QString::fromUtf8(w.mid(eq + 1)));
    }
    return map;
}

std::optional<double> parseNumber(QByteArrayView field)
{
    const char *b = field.data();
    const char *e = b + field.size();
    if (b != e && *b == '+')
        ++b;
    // Most fields are steps, loads and flags: integers, which parse several times faster.
    if (field.size() < 16) {
        long long i = 0;
        const auto [ptr, ec] = std::from_chars(b, e, i);
        if (ec == std::errc() && ptr == e)
            return double(i);
    }
    double v = 0;
    const auto [ptr, ec] = std::from_chars(b, e, v);
    if (ec != std::errc() || ptr != e || !std::isfinite(v))
        return std::nullopt;
    return v;
}

/// Whether `bytes` holds a NUL, scanned in `threads` parts.
bool holdsNul(QByteArrayView bytes, unsigned threads)
{
    const std::size_t size = std::size_t(bytes.size());
    std::atomic_bool found = false;
    parallelParts(int(threads), [&](int part) {
        const auto k = unsigned(part);
        const std::size_t from = size * k / threads, to = size * (k + 1) / threads;
        if (std::memchr(bytes.data() + from, '\0', to - from))
            found = true;
    });
    return found;
}

Error lineError(const QString &name, std::size_t line, const QString &what)
{
    return Error{tr("%1: line %2: %3").arg(name).arg(line).arg(what)};
}

/// What a data row must look like, from the column line.
struct RowFormat
{
    QString name;                   ///< the file, for messages
    std::size_t fieldCount = 0;     ///< numeric columns + the event
    std::vector<int> okColumns;     ///< per servo, its ok column
    std::vector<int> servoOf;       ///< per numeric column, its servo or −1
    std::vector<QString> columnNames;
};

/// One contiguous run of rows parsed by one thread.
struct Chunk
{
    const char *begin = nullptr;
    const char *end = nullptr;
    std::size_t firstLine = 0;    ///< line number of `begin`
    std::size_t lines = 0;
    std::size_t offset = 0;       ///< where its first row is written
    std::size_t rows = 0;
    std::size_t firstDataLine = 0; ///< its first row's line, parsed or not; 0: none
    std::vector<DataEvent> events; ///< rows counted from the chunk's start
    QMap<QString, QString> summary;
    std::size_t summaryLine = 0;
    QString stopped;
    bool truncated = false;
    std::optional<Error> error;
};

/// Splits and checks one data row into `values` (NaN for the empty fields of lost samples).
std::optional<Error> parseRow(const RowFormat &format, QByteArrayView line, std::size_t number,
                              std::vector<QByteArrayView> &fields, std::vector<double> &values, std::vector<char> &lost)
{
    // Fields are a few characters long: a plain scan beats a memchr call per field.
    std::size_t n = 0;
    const char *f = line.data();
    const char *const stop = f + line.size();
    for (const char *c = f;; ++c) {
        if (c == stop || *c == ',') {
            if (n < format.fieldCount)
                fields[n] = QByteArrayView(f, c - f);
            ++n;
            if (c == stop)
                break;
            f = c + 1;
        }
    }
    if (n != format.fieldCount)
        return lineError(format.name, number, tr("expected %1 fields, got %2").arg(format.fieldCount).arg(n));
    for (std::size_t s = 0; s < format.okColumns.size(); ++s) {
        const QByteArrayView ok = fields[std::size_t(format.okColumns[s])];
        if (ok == "0")
            lost[s] = 1;
        else if (ok == "1")
            lost[s] = 0;
        else
            return lineError(format.name, number, tr("column %1: expected 0 or 1, got '%2'")
                                                      .arg(format.columnNames[std::size_t(format.okColumns[s])], shown(ok)));
    }
    for (std::size_t c = 0; c + 1 < format.fieldCount; ++c) {
        const QByteArrayView field = fields[c];
        const int servo = format.servoOf[c];
        if (field.isEmpty()) {
            if (c == 0 || (servo >= 0 && !lost[std::size_t(servo)]))
                return lineError(format.name, number, tr("column %1 is empty").arg(format.columnNames[c]));
            values[c] = kNaN;
            continue;
        }
        if (servo >= 0 && lost[std::size_t(servo)])
            return lineError(format.name, number,
                             tr("column %1 holds a value for a sample marked lost").arg(format.columnNames[c]));
        const std::optional<double> v = parseNumber(field);
        if (!v)
            return lineError(format.name, number,
                             tr("column %1: '%2' is not a number").arg(format.columnNames[c], shown(field)));
        values[c] = *v;
    }
    return std::nullopt;
}

} // namespace

unsigned logReadThreads(const LogReadOptions &options, std::size_t bytes)
{
    // One thread for a small file, where starting threads costs more.
    if (options.threads > 0)
        return unsigned(options.threads);
    return bytes < (std::size_t(8) << 20) ? 1u : unsigned(std::clamp(machineThreads(), 1, 8));
}

Result<LogFile> parseLog(QByteArrayView bytes, const QString &name, const LogReadOptions &options)
{
    if (bytes.isEmpty())
        return Error{tr("%1: the file is empty").arg(name)};
    if (holdsNul(bytes, logReadThreads(options, std::size_t(bytes.size()))))
        return Error{tr("%1: not a Dextra log: it holds binary data").arg(name)};

    LogFile rec;
    rec.path = name;
    LineCursor cursor{bytes.data(), bytes.data() + bytes.size()};

    // Line 1: the format and its version.
    const QByteArrayView first = cursor.next();
    static const QByteArray magic = kLogMagic;
    if (!first.startsWith(magic))
        return lineError(name, 1, tr("not a Dextra log (expected '# dextra-log 1', got '%1')").arg(shown(first)));
    const auto version = parseNumber(first.sliced(magic.size()));
    if (!version || *version != std::floor(*version))
        return lineError(name, 1, tr("the version '%1' is not a number").arg(shown(first.sliced(magic.size()))));
    // Compared as read: a version too large for an int is simply another version.
    if (*version != kLogVersion)
        return lineError(name, 1, tr("dextra-log version %1; this build reads version %2")
                                      .arg(shown(first.sliced(magic.size()))).arg(kLogVersion));
    rec.version = kLogVersion;

    // Header comments, then the column line.
    QMap<int, MotorCalibration> calibrations;
    QSet<int> defaults;
    QByteArrayView columnLine;
    for (;;) {
        if (cursor.atEnd())
            return Error{tr("%1: the file ends in its header (no column line)").arg(name)};
        const QByteArrayView line = cursor.next();
        if (!line.startsWith('#')) {
            columnLine = line;
            break;
        }
        const QByteArrayView text = line.sliced(1).trimmed();
        if (text.startsWith("calibration ")) {
            const QMap<QString, QString> kv = keyValues(text.sliced(12));
            MotorCalibration c;
            bool ok[6] = {};
            const int id = kv.value(QStringLiteral("id")).toInt(&ok[0]);
            c.id = id;
            c.stepRef = kv.value(QStringLiteral("step_ref")).toInt(&ok[1]);
            c.thetaRef = kv.value(QStringLiteral("theta_ref")).toDouble(&ok[2]);
            c.direction = kv.value(QStringLiteral("direction")).toInt(&ok[3]);
            c.minStep = kv.value(QStringLiteral("min_step")).toInt(&ok[4]);
            c.maxStep = kv.value(QStringLiteral("max_step")).toInt(&ok[5]);
            if (!std::all_of(std::begin(ok), std::end(ok), [](bool b) { return b; }) || !c.validate())
                return lineError(name, cursor.number, tr("a calibration line that cannot be read: '%1'").arg(shown(line)));
            calibrations.insert(id, c);
            if (text.contains("(default)"))
                defaults.insert(id);
            continue;
        }
        const qsizetype colon = text.indexOf(':');
        if (colon <= 0)
            continue; // a free comment
        const QString key = QString::fromUtf8(text.first(colon)).trimmed();
        const QByteArrayView value = text.sliced(colon + 1).trimmed();
        if (key == QLatin1String("design")) {
            if (value != "none") {
                rec.designJson = value.toByteArray();
                rec.designLine = cursor.number;
            }
            continue;
        }
        rec.header.insert(key, QString::fromUtf8(value));
    }

    // Columns: time_s first, event last, servo fields as id<N>_<field>.
    const QList<QByteArray> names = columnLine.toByteArray().split(',');
    if (names.size() < 2 || names.constFirst() != "time_s" || names.constLast() != "event")
        return lineError(name, cursor.number,
                         tr("expected the column line 'time_s,…,event', got '%1'").arg(shown(columnLine)));
    const std::size_t fieldCount = std::size_t(names.size());
    const std::size_t numeric = fieldCount - 1;
    rec.columns.resize(numeric);
    static const QRegularExpression servoColumn(QStringLiteral("^id(\\d+)_([a-z_]+)$"));
    for (std::size_t i = 0; i < numeric; ++i) {
        const QString column = QString::fromUtf8(names[qsizetype(i)]);
        if (column.isEmpty())
            return lineError(name, cursor.number, tr("column %1 has no name").arg(i + 1));
        if (rec.columnIndex(column) >= 0)
            return lineError(name, cursor.number, tr("the column '%1' stands twice").arg(column));
        rec.columns[i].name = column;
        const QRegularExpressionMatch m = servoColumn.match(column);
        if (m.hasMatch()) {
            const int id = m.captured(1).toInt();
            auto it = std::find_if(rec.servos.begin(), rec.servos.end(), [id](const LoggedServo &s) { return s.id == id; });
            if (it == rec.servos.end()) {
                LoggedServo s;
                s.id = id;
                s.calibration = calibrations.value(id, MotorCalibration{});
                s.calibration.id = id;
                s.defaultCalibration = !calibrations.contains(id) || defaults.contains(id);
                rec.servos.push_back(s);
                it = rec.servos.end() - 1;
            }
            const QString field = m.captured(2);
            int *slot = field == QLatin1String("ok")            ? &it->ok
                        : field == QLatin1String("position")    ? &it->position
                        : field == QLatin1String("theta_rad")   ? &it->theta
                        : field == QLatin1String("speed")       ? &it->speed
                        : field == QLatin1String("load")        ? &it->load
                        : field == QLatin1String("voltage")     ? &it->voltage
                        : field == QLatin1String("temperature") ? &it->temperature
                        : field == QLatin1String("status")      ? &it->status
                                                                : nullptr;
            if (slot)
                *slot = int(i);
        }
    }
    for (const LoggedServo &s : rec.servos)
        if (s.ok < 0 || s.position < 0)
            return lineError(name, cursor.number, tr("servo %1 has no ok or position column").arg(s.id));
    rec.flexTime = rec.columnIndex(QStringLiteral("flex_time_s"));
    rec.flex1 = rec.columnIndex(QStringLiteral("flex1_mv"));
    rec.flex2 = rec.columnIndex(QStringLiteral("flex2_mv"));

    // Which servo a column belongs to, so a lost sample's fields are checked to be empty.
    RowFormat format;
    format.name = name;
    format.fieldCount = fieldCount;
    format.servoOf.assign(numeric, -1);
    for (std::size_t s = 0; s < rec.servos.size(); ++s) {
        const LoggedServo &r = rec.servos[s];
        format.okColumns.push_back(r.ok);
        for (int c : {r.position, r.theta, r.speed, r.load, r.voltage, r.temperature, r.status})
            if (c >= 0)
                format.servoOf[std::size_t(c)] = int(s);
    }
    for (const DataColumn &c : rec.columns)
        format.columnNames.push_back(c.name);

    // The rows, in chunks parsed in parallel, each written straight into its place: chunk k
    // starts at the number of lines before it (every row is a line), and the few gaps that
    // comment lines leave are closed afterwards by moving rows down within the same columns.
    const char *const data = cursor.p;
    const std::size_t dataBytes = std::size_t(cursor.end - data);
    const unsigned threads = logReadThreads(options, dataBytes);
    std::vector<Chunk> chunks(threads);
    const char *from = data;
    for (unsigned k = 0; k < threads; ++k) {
        const char *to = k + 1 == threads ? cursor.end : data + dataBytes * (k + 1) / threads;
        if (k + 1 < threads) {
            const char *eol = static_cast<const char *>(std::memchr(to, '\n', std::size_t(cursor.end - to)));
            to = eol ? eol + 1 : cursor.end;
        }
        to = std::max(to, from);
        chunks[k].begin = from;
        chunks[k].end = to;
        from = to;
    }
    parallelParts(int(threads), [&](int k) {
        Chunk &c = chunks[std::size_t(k)];
        c.lines = std::size_t(std::count(c.begin, c.end, '\n'))
                  + (c.end == cursor.end && c.end > c.begin && c.end[-1] != '\n' ? 1 : 0);
    });
    std::size_t linesBefore = 0;
    for (Chunk &c : chunks) {
        c.firstLine = cursor.number + 1 + linesBefore;
        c.offset = linesBefore;
        linesBefore += c.lines;
    }
    for (DataColumn &c : rec.columns)
        c.values.resize(linesBefore); // uninitialised: each worker writes, and faults in, its own rows
    std::vector<double *> out(numeric);
    for (std::size_t c = 0; c < numeric; ++c)
        out[c] = rec.columns[c].values.data();

    const auto parseChunk = [&](Chunk &chunk, bool reports) {
        LineCursor lines{chunk.begin, chunk.end, chunk.firstLine - 1};
        std::vector<QByteArrayView> fields(fieldCount);
        std::vector<double> values(numeric);
        std::vector<char> lost(format.okColumns.size());
        for (bool firstLine = true; !lines.atEnd(); firstLine = false) {
            if (firstLine || (lines.number & 0xFFFF) == 0) {
                if (options.cancel && options.cancel->load(std::memory_order_relaxed)) {
                    chunk.error = Error{tr("%1: reading was cancelled").arg(name)};
                    return;
                }
                if (reports && options.progress)
                    options.progress(double(lines.p - data) / double(dataBytes) * threads);
            }
            const QByteArrayView line = lines.next();
            if (line.startsWith('#')) {
                const QByteArrayView text = line.sliced(1).trimmed();
                if (text.startsWith("summary:")) {
                    chunk.summary = keyValues(text.sliced(8).trimmed());
                    chunk.summaryLine = lines.number;
                } else if (text.startsWith("stopped:")) {
                    chunk.stopped = QString::fromUtf8(text.sliced(8).trimmed());
                }
                continue;
            }
            if (!lines.lastHadNewline) {
                chunk.truncated = true; // the last row was being written when the log was cut
                break;
            }
            if (line.isEmpty())
                continue;
            if (chunk.firstDataLine == 0)
                chunk.firstDataLine = lines.number;
            if (chunk.summaryLine) {
                chunk.error = lineError(name, lines.number, tr("a row after the summary"));
                return;
            }
            if (auto e = parseRow(format, line, lines.number, fields, values, lost)) {
                chunk.error = std::move(e);
                return;
            }
            if (chunk.rows > 0 && !(values[0] > out[0][chunk.offset + chunk.rows - 1])) {
                chunk.error = lineError(name, lines.number, tr("time %1 s does not come after %2 s")
                                                                .arg(values[0]).arg(out[0][chunk.offset + chunk.rows - 1]));
                return;
            }
            const std::size_t row = chunk.offset + chunk.rows;
            for (std::size_t c = 0; c < numeric; ++c)
                out[c][row] = values[c];
            if (!fields.back().isEmpty())
                chunk.events.push_back({chunk.rows, values[0], QString::fromUtf8(fields.back())});
            ++chunk.rows;
        }
    };
    parallelParts(int(threads), [&](int k) { parseChunk(chunks[std::size_t(k)], k == 0); });

    // The first error in file order wins, as if one thread had read every line: within a
    // chunk, the checks against earlier chunks (a summary before it, its first row's time)
    // concern its first row, which comes before any error the chunk found on its own (a first
    // row that parsed comes before the error; one that did not is the error). Then compaction.
    std::optional<std::size_t> summaryLine;
    for (std::size_t k = 0; k < chunks.size(); ++k) {
        Chunk &c = chunks[k];
        if (c.firstDataLine && summaryLine)
            return lineError(name, c.firstDataLine, tr("a row after the summary"));
        if (c.rows > 0 && rec.rows > 0 && !(out[0][c.offset] > out[0][rec.rows - 1]))
            return lineError(name, c.firstDataLine, tr("time %1 s does not come after %2 s")
                                                        .arg(out[0][c.offset]).arg(out[0][rec.rows - 1]));
        if (c.error)
            return *c.error;
        if (c.offset != rec.rows)
            for (std::size_t col = 0; col < numeric; ++col)
                std::memmove(out[col] + rec.rows, out[col] + c.offset, c.rows * sizeof(double));
        for (DataEvent &e : c.events) {
            e.row += rec.rows;
            rec.events.push_back(std::move(e));
        }
        rec.rows += c.rows;
        if (c.summaryLine) {
            summaryLine = c.summaryLine;
            rec.summary = c.summary;
        }
        if (!c.stopped.isEmpty())
            rec.stopped = c.stopped;
        rec.truncated = rec.truncated || c.truncated;
    }
    for (DataColumn &c : rec.columns)
        c.values.resize(rec.rows); // shrinking keeps the allocation: no copy
    return rec;
}

} // namespace dextra
