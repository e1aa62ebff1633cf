// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "common/backgroundjob.h"

#include "dextra/design/designmap.h"

#include <QWidget>

#include <optional>

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace dextra {

class DesignModel;

/**
 * The design-space map: a heat map of one result (J, Δθ_A, stroke time, force
 * margin, feasibility) of each design's optimal stroke over two design variables, with a colour
 * scale, axis titles in mm, and the current design marked. Clicking a cell moves the design
 * there as one undoable edit.
 *
 * The core computes it (computeDesignMap) as a BackgroundJob, coarse-to-fine, so a first picture
 * comes within a few tens of milliseconds; each level arrives as a queued copy. Moving the
 * design along the map's own axes changes nothing but the marker; changing anything else
 * recomputes, with one run in flight and the latest request waiting (a newer request cancels
 * the running one). While inactive it computes nothing and catches up when activated. GUI thread only.
 */
class DesignMapView : public QWidget
{
    Q_OBJECT

public:
    explicit DesignMapView(DesignModel *model, QWidget *parent = nullptr);

    /// The map shown (its last level so far); nullopt before the first arrives.
    const std::optional<DesignMap> &map() const { return m_map; }
    const DesignMapSpec &spec() const { return m_spec; }
    /// Sets axes, result and size and recomputes.
    void setSpec(const DesignMapSpec &spec);
    bool isComputing() const { return m_job.isRunning(); }
    /// Only an active map computes (a dock behind another tab stays "visible" in Qt, covered):
    /// the workspace sets it from the dock's visibilityChanged(). Activating catches up.
    void setActive(bool active);
    bool isActive() const { return m_active; }
    /// How many map computations were started (tests: moving on the axes starts none).
    int runsStarted() const { return m_runsStarted; }
    /// The painted heat map; centre of cell (ix, iy) in its coordinates, for clicks.
    QWidget *heatMap() const { return m_heat; }
    QPoint cellCentre(int ix, int iy) const;

    /// Axis bounds for a variable around a design value: ±50 % for the radii and H, ±30 mm for L.
    static MapAxis axisAround(DesignVariable v, double value, int size);

public Q_SLOTS:
    /// Puts the axes around the current design (±50 %) and recomputes.
    void recentre();
    void cancel();

Q_SIGNALS:
    /// A level of the map arrived (coarse-to-fine: several per computation).
    void mapUpdated();

private:
    friend class DesignMapHeat;
    void requestMap();
    void start();
    void deliver(const DesignMap &map);
    void clicked(int ix, int iy);
    void specFromControls();
    void updateStatus();

    DesignModel *m_model;
    DesignMapSpec m_spec;
    std::optional<DesignMap> m_map;
    QComboBox *m_x;
    QComboBox *m_y;
    QComboBox *m_result;
    QSpinBox *m_size;
    QPushButton *m_recentre;
    QPushButton *m_cancel;
    QProgressBar *m_progress;
    QLabel *m_status;
    QWidget *m_heat;

    Design m_runBasis;       ///< what the current run computes
    DesignMapSpec m_runSpec;
    bool m_active = false;
    bool m_userCancelled = false; ///< Cancel stopped the last run (not a newer request)
    bool m_updatingControls = false;
    int m_runsStarted = 0;
    BackgroundJob<DesignMap> m_job; ///< progress in ‰ of the cells, the levels as partial maps
};

} // namespace dextra
