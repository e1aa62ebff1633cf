// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/common/result.h"

#include <QByteArray>
#include <QString>

/**
 * Whole-file reads and writes, as every format does them: a write replaces the old file only
 * once the new one is complete (QSaveFile: a temporary file, then a rename), and a read takes
 * at most the format's size limit.
 */
namespace dextra {

/// Writes `bytes` to `path` atomically: on any failure the old file is untouched. The error
/// names the path and the cause.
Status writeFileAtomically(const QString &path, const QByteArray &bytes);

/// The whole file at `path`, at most `limit` bytes; `what` names the format in the error
/// ("a design file"). The error starts with the path.
Result<QByteArray> readFileLimited(const QString &path, qint64 limit, const QString &what);

} // namespace dextra
