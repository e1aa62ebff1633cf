// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "common/backgroundjob.h"
#include "common/units.h"

#include "dextra/design/designfile.h"
#include "dextra/design/loadprediction.h"
#include "dextra/design/operatingpoint.h"
#include "dextra/design/stroke.h"
#include "dextra/design/sweep.h"

#include <QObject>
#include <QString>

#include <atomic>
#include <optional>
#include <vector>

class QUndoStack;

namespace dextra {

/**
 * Everything an edit can change, kept by value so undo/redo restore it exactly: the document
 * (the core's design file), the start angle the designer chose by dragging the lever included
 * (DesignDocument::thetaA0; none: the sweep's optimum).
 */
struct DesignState
{
    DesignDocument document;

    bool operator==(const DesignState &) const = default;
};

/**
 * The core's answer for one design state: validation, the start-angle sweep with its Fig. 5
 * curves, and the stroke shown on the canvas (manual θ_A0 or the optimum) sampled for drawing.
 * Every number in here comes from the core; nothing is derived again in the GUI.
 */
struct DesignAnalysis
{
    bool valid = false;       ///< validateDesign() passed and sweep() ran
    QString error;            ///< validateDesign()/sweep() message when !valid
    SweepResult sweep;        ///< when valid
    double thetaA0 = 0;       ///< the shown start angle (rad), always finite
    bool manualStart = false; ///< thetaA0 was chosen by the user
    Stroke stroke;            ///< the shown stroke (evaluateStroke at thetaA0, or sweep.best)
    std::vector<TrajectorySample> samples;        ///< the shown stroke, for canvas and plots
    std::vector<TrajectorySample> optimumSamples; ///< the optimum's stroke (= samples unless manual)
    Pose startPose;           ///< evaluatePose at thetaA0 (drawn even when infeasible)
    /// The load-aware prediction of the shown stroke, with tension samples for the plot.
    LoadPrediction load;
    /// The hand's operating point on the shown stroke (the motors' poses, as Control, Play and
    /// the firmware export use them); none when the stroke is infeasible or a pose is outside a
    /// motor's soft limits, and then operatingPointError says why.
    std::optional<OperatingPoint> operatingPoint;
    QString operatingPointError;
    Design design;            ///< the design analysed (its limits go into the reasons)
    /// The stroke the reason is about: the shown one, or the sweep's closest candidate.
    Stroke reasonStroke;
    /// Why the shown stroke cannot be used, with lengths in mm and angles in `unit`; empty when
    /// it can.
    QString problem(AngleUnit unit = AngleUnit::Degrees) const;
};

/// Why `s` is infeasible in display units (mm, `unit`) with sensible digits; the core's own
/// words where there is nothing to convert.
QString describeInfeasibility(const Stroke &s, const Design &d, AngleUnit unit);

/**
 * The closed-form optimum in words for the Stroke box: always exactly two short lines, whether
 * it applies or which bound binds, so the label's size does not change while a drag crosses
 * from one case to the other. Angles in `unit`, lengths in mm.
 */
QString describeAnalyticOptimum(const AnalyticOptimum &o, const Design &d, AngleUnit unit);

/// Computes an analysis on any thread (pure; inputs by value). `cancel` stops the sweep early.
DesignAnalysis analyzeDesign(const DesignState &state, int curveSamples, const std::atomic_bool *cancel = nullptr);

/**
 * The open design and its undo history. All edits go through apply() (one QUndoCommand each,
 * mergeable for drags); the analysis is recomputed from the core after every change. Exact
 * solver: synchronously (a sweep of 100 candidates takes about a millisecond). Paper solver:
 * as a BackgroundJob, the latest request superseding the one in flight (whose result is dropped)
 * and waiting for it to stop. GUI thread only.
 */
class DesignModel : public QObject
{
    Q_OBJECT

public:
    /// Merge ids of undo commands (QUndoCommand::id); edits of one kind merge while dragging.
    enum EditId {
        EditNone = -1,
        EditPulleyCentre = 1,
        EditLeverTip,
        EditPulleyRim,
        EditParameter, ///< + field index, see ParameterPanel
    };

    explicit DesignModel(QObject *parent = nullptr);
    ~DesignModel() override;

    const DesignState &state() const { return m_state; }
    const Design &design() const { return m_state.document.design; }
    const DesignAnalysis &analysis() const { return m_analysis; }
    bool analysisPending() const { return m_job.isRunning(); }
    QUndoStack *undoStack() const { return m_undoStack; }

    /**
     * Records an edit as one undoable step. With `mergeable` the step merges into the
     * previous one of the same `id` (a drag calls this on every move, mergeable after the first).
     * No-op when `next` equals the current state.
     */
    void apply(const DesignState &next, const QString &text, int id = EditNone, bool mergeable = false);
    /// True while apply() records a step that merges into the previous one (a drag going on):
    /// views keep their framing then instead of refitting on every move.
    bool isContinuingEdit() const { return m_continuingEdit; }
    /// A drag or a run of merged steps ended: views refit (editFinished()).
    void finishEdit();
    /// Convenience: apply() with only the design changed.
    void applyDesign(const Design &design, const QString &text, int id = EditNone, bool mergeable = false);

    /// Replaces the whole document (New/Open): clears the history, marks it clean.
    void resetDocument(const DesignDocument &doc, const QString &filePath);
    QString filePath() const { return m_filePath; }
    void setFilePath(const QString &path);
    bool isModified() const;
    void markSaved();

    /// Used by undo commands only: sets the state without recording anything.
    void setStateDirect(const DesignState &state);

    // Compare (Fig. 7 / Table IV): a pinned reference design.
    void pinReference();
    void clearReference();
    bool hasReference() const { return m_reference.has_value(); }
    const DesignState &reference() const { return *m_reference; }
    const DesignAnalysis &referenceAnalysis() const { return m_referenceAnalysis; }

    /// cos φ samples per Fig. 5 curve.
    static constexpr int kCurveSamples = 40;

Q_SIGNALS:
    void stateChanged();
    void analysisChanged();
    void editFinished();
    void referenceChanged();
    void modifiedChanged(bool modified);
    void filePathChanged(const QString &path);

private:
    void recompute();

    DesignState m_state;
    DesignAnalysis m_analysis;
    std::optional<DesignState> m_reference;
    DesignAnalysis m_referenceAnalysis;
    QUndoStack *m_undoStack = nullptr;
    QString m_filePath;

    bool m_continuingEdit = false;
    BackgroundJob<DesignAnalysis> m_job;          ///< the full analysis of a heavy design
    BackgroundJob<DesignAnalysis> m_referenceJob; ///< the same for the pinned reference
};

} // namespace dextra
