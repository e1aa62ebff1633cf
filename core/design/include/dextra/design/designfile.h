// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/design/design.h"
#include "dextra/common/servounits.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

#include <optional>

#include <vector>

namespace dextra {

/**
 * The parameter-set file (`format: "dextra-design"`, `version: 1`), documented in docs/formats.md §2.
 * Keys the app does not know are kept in `extra` and written back, so other tools'
 * sections survive a load/save round trip.
 */
struct DesignDocument
{
    Design design;
    /// `theta_a0`: the stroke's start angle the designer chose (rad); none: the sweep's optimum.
    /// The operating point (operatingpoint.h) of every user of the design starts here.
    std::optional<double> thetaA0;
    std::vector<MotorCalibration> motors; ///< the "motors" section (may be empty)
    QString notes;
    QJsonObject extra;                    ///< unknown top-level keys, kept verbatim

    bool operator==(const DesignDocument &) const = default;
};

constexpr int kDesignFormatVersion = 1;
inline constexpr char kDesignFormatName[] = "dextra-design";

/// Parses and validates; the error names the field (e.g. "R_A: must be > 0, got -0.1").
Result<DesignDocument> parseDesignDocument(const QByteArray &json);
Result<DesignDocument> loadDesignDocument(const QString &path);

QByteArray serializeDesignDocument(const DesignDocument &doc);
/// The same document on one line (compact JSON): what a log's `# design:` header carries.
QByteArray compactDesignJson(const DesignDocument &doc);
/// Atomic (QSaveFile): on any failure the old file is untouched.
Status saveDesignDocument(const DesignDocument &doc, const QString &path);

} // namespace dextra
