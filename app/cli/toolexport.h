// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/common/result.h"
#include "dextra/design/designfile.h"
#include "dextra/design/stroke.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

/// The `export` formats for other tools and fabrication (interopcommands.cpp), which `export`
/// (designcommands.cpp) offers beside the design's own.
namespace dextra::cli {

QStringList toolExportFormats();
bool toolExportNeedsStroke(const QString &format);
/// The design's name in provenance lines: its file's base name.
QString designNameOf(const QString &designPath);
/// The bytes of one tool format; `stroke` is the chosen stroke where the format needs one.
Result<QByteArray> toolExport(const QString &format, const DesignDocument &doc, const QString &designName,
                              const Stroke *stroke);

} // namespace dextra::cli
