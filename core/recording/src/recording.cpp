// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/recording/recording.h"

#include "dextra/common/parallel.h"
#include "dextra/formats/latencylog.h"
#include "dextra/formats/speedtesttable.h"

#include <QCoreApplication>
#include <QFile>

#include <algorithm>

#include <sys/mman.h>

namespace dextra {

namespace {

QString tr(const char *text)
{
    return QCoreApplication::translate("dextra", text);
}

/// A result table as a Recording: no servos, no design.
Result<Recording> fromTable(Result<ColumnTable> table, Recording::Format format)
{
    if (!table)
        return table.error();
    Recording rec;
    static_cast<ColumnTable &>(rec) = std::move(*table);
    rec.format = format;
    rec.blocks.resize(rec.columns.size());
    for (std::size_t c = 0; c < rec.columns.size(); ++c)
        rec.blocks[c] = summariseMinMax(rec.columns[c].values);
    return rec;
}

} // namespace

Result<Recording> parseRecording(QByteArrayView bytes, const QString &name, const LogReadOptions &options)
{
    if (bytes.startsWith(kSpeedTestMagic))
        return fromTable(parseSpeedTestTable(bytes, name), Recording::Format::SpeedTest);
    if (bytes.startsWith(kLatencyLogMagic))
        return fromTable(parseLatencyLog(bytes, name), Recording::Format::PlayLatency);
    Result<LogFile> log = parseLog(bytes, name, options);
    if (!log)
        return log.error();
    Recording rec;
    static_cast<LogFile &>(rec) = std::move(*log);
    if (rec.designJson) {
        Result<DesignDocument> doc = parseDesignDocument(*rec.designJson);
        if (!doc)
            return Error{tr("%1: line %2: %3")
                             .arg(name)
                             .arg(rec.designLine)
                             .arg(tr("the design cannot be read: %1").arg(doc.errorString()))};
        rec.design = std::move(*doc);
    }
    // The columns' block extremes, on as many threads as read the rows.
    rec.blocks.resize(rec.columns.size());
    const unsigned summarisers =
        std::min<unsigned>(logReadThreads(options, std::size_t(bytes.size())), unsigned(rec.columns.size()));
    parallelParts(int(summarisers), [&](int k) {
        for (std::size_t c = std::size_t(k); c < rec.columns.size(); c += summarisers)
            rec.blocks[c] = summariseMinMax(rec.columns[c].values);
    });
    if (options.progress)
        options.progress(1.0);
    return rec;
}

Result<Recording> readRecording(const QString &path, const LogReadOptions &options)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return Error{tr("%1: cannot open: %2").arg(path, file.errorString())};
    if (file.size() == 0)
        return Error{tr("%1: the file is empty").arg(path)};
    // Mapped, not read: a large log need not be copied. MAP_POPULATE maps all its pages at
    // once, where touching them one by one costs a page fault each.
    const std::size_t size = std::size_t(file.size());
    void *mapped = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, file.handle(), 0);
    if (mapped == MAP_FAILED)
        return parseRecording(file.readAll(), path, options);
    Result<Recording> r = parseRecording(QByteArrayView(static_cast<const char *>(mapped), qsizetype(size)), path, options);
    ::munmap(mapped, size);
    return r;
}

} // namespace dextra
