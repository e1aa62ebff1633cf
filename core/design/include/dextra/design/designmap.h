// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/design/designoptimizer.h"
#include "dextra/common/result.h"

#include <QString>
#include <QStringList>

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace dextra {

/// The number a design-space map shows per cell, each from the cell's optimal stroke.
enum class MapResult {
    CostJ,       ///< J at the optimum (rad)
    DeltaThetaA, ///< Δθ_A at the optimum (rad)
    StrokeTime,  ///< load-aware stroke time (s); cells whose finger does not close have none
    ForceMargin, ///< minimum available/required tendon tension along the stroke
    Feasibility, ///< 1: feasible and closes, 0.5: feasible stroke the servo cannot finish, 0: infeasible
};

QString mapResultName(MapResult r); ///< "J", "delta_theta_a", "time", "force", "feasible" (the CLI's words)
std::optional<MapResult> mapResultFromName(const QString &name);
QStringList mapResultNames();

/// One axis of a map: a design variable over [lower, upper] in `size` evenly spaced values.
struct MapAxis
{
    DesignVariable variable = DesignVariable::RA;
    double lower = 0; ///< m
    double upper = 0; ///< m
    int size = 50;

    double valueAt(int i) const { return size > 1 ? lower + (upper - lower) * i / (size - 1) : lower; }
    /// The nearest cell index of `value`, clamped to [0, size − 1].
    int indexOf(double value) const;

    bool operator==(const MapAxis &) const = default;
};

struct DesignMapSpec
{
    MapAxis x{DesignVariable::RA, 0.05, 0.15, 50};
    MapAxis y{DesignVariable::H, 0.08, 0.16, 50};
    MapResult result = MapResult::StrokeTime;
    int candidates = 12; ///< start-angle grid per cell before the continuous refinement

    bool operator==(const DesignMapSpec &) const = default;
};

/// Limits enforced by computeDesignMap().
struct DesignMapLimits
{
    static constexpr int maxSize = 1000;   ///< cells per axis
    static constexpr int minCandidates = 2;
    static constexpr int maxCandidates = 1000;
    static constexpr int maxThreads = 256;
};

/// Per cell: computed or not yet, and whether its value means anything.
enum class CellState : std::uint8_t { Pending, Feasible, Infeasible };

/**
 * A heat map over two design variables. Cells are row-major with y the row: cell (ix, iy) is
 * index iy·x.size + ix. While a map is being refined coarse-to-fine, only the cells on the grid
 * of `stride` are computed; display() shows each cell as its covering computed one.
 */
struct DesignMap
{
    DesignMapSpec spec;
    Design basis;                  ///< the design whose other parameters the map holds fixed
    std::vector<double> values;    ///< the result per cell (0 where not Feasible)
    std::vector<CellState> states;
    int stride = 0;                ///< finest completed level: every cell on multiples of it is done (0: none)
    bool cancelled = false;

    int index(int ix, int iy) const { return iy * spec.x.size + ix; }
    /// The cell drawn at (ix, iy): itself when computed, else its covering cell of the coarse level.
    int displayIndex(int ix, int iy) const;
    bool complete() const { return stride == 1 && !cancelled; }
    /// Smallest and largest value over the Feasible cells ({0, 0} when there is none).
    std::pair<double, double> range() const;
};

/// Called on the calling thread: samples done of the total; return false to cancel.
using MapProgress = std::function<bool(int done, int total)>;
/// Called on the calling thread after each coarse-to-fine level with the map so far.
using MapLevel = std::function<void(const DesignMap &)>;

struct DesignMapOptions
{
    int threads = 0;           ///< worker threads, the calling one included (0: every core, machineThreads())
    int coarsestStride = 8;    ///< first level computes every 8th cell per axis, then 4, 2, 1 (1: no levels)
    const std::atomic_bool *cancel = nullptr; ///< polled between chunks of cells
    MapProgress progress;
    MapLevel level;
};

/// The design of cell (ix, iy): `basis` with the two axis variables set.
Design mapCellDesign(const Design &basis, const DesignMapSpec &spec, int ix, int iy);

/**
 * The result of one design at its optimal stroke (exact sweep of `candidates` start angles,
 * refined), with predictLoad for the time and the force margin. `state` says whether the
 * returned value means anything.
 */
double evaluateMapCell(const Design &d, MapResult result, int candidates, CellState *state);

/**
 * Whether a map of `basis` is still the map of `design`: they differ at most in the two axis
 * variables (moving the current design across the map does not change the map).
 */
bool sameMapBasis(const Design &basis, const Design &design, const DesignMapSpec &spec);

/// The spec's own checks (see computeDesignMap()): an Error naming the field, value and limit.
Status validateDesignMapSpec(const DesignMapSpec &spec);

/**
 * Validates the spec (same variable twice, bad bounds or sizes: an Error naming the field, the
 * value and the limit) and the design, then computes every cell coarse-to-fine on `threads`
 * threads. Deterministic: each cell depends only on its design. A cancelled map is returned
 * with `cancelled` set and the levels done so far.
 */
Result<DesignMap> computeDesignMap(const Design &basis, const DesignMapSpec &spec, const DesignMapOptions &options = {});

/// The map as CSV: one row per cell, `x_<name>_m,y_<name>_m,<result>,valid` (valid 0: the cell
/// has no value, e.g. an infeasible design's stroke time; the value column is then empty).
QByteArray designMapCsv(const DesignMap &map);

} // namespace dextra
