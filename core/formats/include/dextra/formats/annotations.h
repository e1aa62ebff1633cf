// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/common/result.h"

#include <QByteArray>
#include <QString>

#include <vector>

namespace dextra {

/// A note a user put on a recording at a time (s, the recording's own time axis).
struct Annotation
{
    double time = 0;
    QString text;
    bool operator==(const Annotation &) const = default;
};

/// Beside the recording: LOG.csv → LOG.csv.annotations.json.
QString annotationsPath(const QString &recordingPath);

constexpr int kMaxAnnotationLength = 500; ///< characters of one note

/**
 * The annotations file: {"format": "dextra-annotations", "version": 1, "recording": "LOG.csv",
 * "annotations": [{"time_s": 1.25, "text": "…"}, …]}, sorted by time. Reading refuses, with the
 * field and the reason, anything else: not JSON, another format or a newer version, a time that
 * is not a finite number, a text that is empty or longer than kMaxAnnotationLength.
 */
QByteArray serializeAnnotations(const std::vector<Annotation> &annotations, const QString &recordingName);
Result<std::vector<Annotation>> parseAnnotations(const QByteArray &bytes, const QString &name);

/// The recording's annotations; none (and no error) when it has no annotations file. The
/// error starts with the file's path.
Result<std::vector<Annotation>> loadAnnotations(const QString &recordingPath);
/// Writes them atomically beside the recording (an empty list writes an empty list).
Status saveAnnotations(const QString &recordingPath, const std::vector<Annotation> &annotations);

} // namespace dextra
