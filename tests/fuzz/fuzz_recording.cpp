// SPDX-License-Identifier: GPL-3.0-or-later
// The log reader (Dextra log CSV) on arbitrary bytes. A read that succeeds holds only what a
// log can: time finite and strictly increasing, every column one value per row, a value exactly
// where the servo's sample was not lost (NaN where it was), events on rows that exist. And the
// outcome, value for value or word for word of the error, does not depend on how many threads
// split the rows between them.
#include "require.h"
#include "dextra/recording/recording.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

using dextra::fuzz::require;
using namespace dextra;

namespace {

bool sameValue(double a, double b)
{
    return std::memcmp(&a, &b, sizeof a) == 0; // NaN equals NaN, −0 differs from 0
}

bool sameServo(const LoggedServo &a, const LoggedServo &b)
{
    return a.id == b.id && a.ok == b.ok && a.position == b.position && a.theta == b.theta && a.speed == b.speed
           && a.load == b.load && a.voltage == b.voltage && a.temperature == b.temperature && a.status == b.status
           && a.calibration == b.calibration && a.defaultCalibration == b.defaultCalibration;
}

bool sameRecording(const Recording &a, const Recording &b)
{
    if (a.version != b.version || a.header != b.header || a.design != b.design || a.rows != b.rows
        || a.flexTime != b.flexTime || a.flex1 != b.flex1 || a.flex2 != b.flex2 || a.summary != b.summary
        || a.stopped != b.stopped || a.truncated != b.truncated || a.servos.size() != b.servos.size()
        || a.columns.size() != b.columns.size() || a.events.size() != b.events.size())
        return false;
    for (std::size_t s = 0; s < a.servos.size(); ++s)
        if (!sameServo(a.servos[s], b.servos[s]))
            return false;
    for (std::size_t c = 0; c < a.columns.size(); ++c) {
        if (a.columns[c].name != b.columns[c].name || a.columns[c].values.size() != b.columns[c].values.size())
            return false;
        for (std::size_t r = 0; r < a.columns[c].values.size(); ++r)
            if (!sameValue(a.columns[c].values[r], b.columns[c].values[r]))
                return false;
    }
    for (std::size_t e = 0; e < a.events.size(); ++e)
        if (a.events[e].row != b.events[e].row || !sameValue(a.events[e].time, b.events[e].time)
            || a.events[e].text != b.events[e].text)
            return false;
    return true;
}

void checkRecording(const Recording &rec)
{
    require(!rec.columns.empty() && rec.columns.front().name == QLatin1String("time_s"), "column 0 is not time_s");
    for (const DataColumn &c : rec.columns) {
        require(c.values.size() == rec.rows, "a column holds more or fewer values than there are rows");
        for (double v : c.values)
            require(!std::isinf(v), "an infinite value");
    }
    const ColumnValues &time = rec.time();
    for (std::size_t r = 0; r < rec.rows; ++r) {
        require(std::isfinite(time[r]), "a time that is not a finite number");
        require(r == 0 || time[r] > time[r - 1], "time does not increase");
    }
    const auto column = [&](int index) -> const ColumnValues & {
        require(index > 0 && std::size_t(index) < rec.columns.size(), "a servo field outside the columns");
        return rec.columns[std::size_t(index)].values;
    };
    for (const LoggedServo &s : rec.servos) {
        const ColumnValues &ok = column(s.ok);
        for (int field : {s.position, s.theta, s.speed, s.load, s.voltage, s.temperature, s.status}) {
            if (field < 0)
                continue;
            const ColumnValues &values = column(field);
            for (std::size_t r = 0; r < rec.rows; ++r) {
                require(ok[r] == 0 || ok[r] == 1, "an ok flag other than 0 or 1");
                require(std::isnan(values[r]) == (ok[r] == 0), "a value for a lost sample, or none for a good one");
            }
        }
    }
    for (std::size_t e = 0; e < rec.events.size(); ++e) {
        const DataEvent &ev = rec.events[e];
        require(ev.row < rec.rows, "an event on a row that does not exist");
        require(e == 0 || ev.row > rec.events[e - 1].row, "two events on one row, or out of order");
        require(sameValue(ev.time, time[ev.row]), "an event's time is not its row's");
        require(!ev.text.isEmpty(), "an empty event");
    }
    for (int flex : {rec.flexTime, rec.flex1, rec.flex2})
        require(flex == -1 || (flex > 0 && std::size_t(flex) < rec.columns.size()), "a flex column outside the columns");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const QByteArrayView bytes(reinterpret_cast<const char *>(data), qsizetype(size));
    const QString name = QStringLiteral("fuzz.csv");
    LogReadOptions one;
    one.threads = 1;
    const Result<Recording> reference = parseRecording(bytes, name, one);
    if (reference.ok()) {
        checkRecording(reference.value());
    } else {
        require(!reference.errorString().isEmpty(), "an error without a message");
        require(reference.errorString().startsWith(name + QLatin1Char(':')), "an error that does not name the file");
    }
    for (unsigned threads : {2u, 3u, 7u}) {
        LogReadOptions split;
        split.threads = threads;
        const Result<Recording> r = parseRecording(bytes, name, split);
        require(r.ok() == reference.ok(), "success depends on how the rows are split between threads");
        if (r.ok())
            require(sameRecording(r.value(), reference.value()), "the values depend on how the rows are split");
        else
            require(r.errorString() == reference.errorString(), "the error depends on how the rows are split");
    }
    return 0;
}
