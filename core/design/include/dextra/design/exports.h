// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/design/designfile.h"
#include "dextra/design/operatingpoint.h"
#include "dextra/design/stroke.h"
#include "dextra/design/sweep.h"

#include <QByteArray>

namespace dextra {

/// Trajectory CSV: one row per sample, header with units; '#' comment lines name the design.
QByteArray trajectoryCsv(const Design &d, const Stroke &stroke, const std::vector<TrajectorySample> &samples);

/// Sweep CSV: one row per candidate (θ_A0, Δθ_A, J, cos φ0, cos φ_min, …, feasible, reason).
QByteArray sweepCsv(const SweepResult &sweep);

/**
 * A C header for the published `rps_demo_nano.ino` firmware: per motor the extension and flexion
 * goal positions of the operating point `op` of `doc` (operatingPoint()), in servo steps.
 */
QByteArray firmwareHeader(const DesignDocument &doc, const OperatingPoint &op);

} // namespace dextra
