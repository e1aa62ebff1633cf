// SPDX-License-Identifier: GPL-3.0-or-later
#include "design/designmodel.h"

#include "design/designcommands.h"

#include "dextra/design/papersolver.h"

#include <QCoreApplication>
#include <QUndoStack>

#include <cmath>
#include <numbers>

namespace dextra {

namespace {

/// Points of the required/available tension curves (tensionplot.h); a few µs of the analysis.
constexpr int kTensionSamples = 60;

constexpr int kSamplesPerStroke = 64;
/// Up to this many candidates every one gets its Fig. 5 curve from the sweep.
constexpr int kCurvesForAll = 500;
constexpr int kCurveSpread = 12;
/// Above this many candidates an exact sweep is no longer "instant": it runs on a worker.
constexpr int kSyncCandidates = 2000;
/// Candidates of the instant preview shown while a heavy sweep runs.
constexpr int kPreviewCandidates = 200;

/// A sweep that would stall the GUI: the paper solver, or a very fine grid.
bool isHeavy(const Design &d)
{
    return d.solver == Solver::Paper || d.candidates > kSyncCandidates;
}

/// The quick stand-in for a heavy sweep: exact solver, a coarser grid.
DesignState previewOf(DesignState s)
{
    s.document.design.solver = Solver::Exact;
    s.document.design.candidates = std::min(s.document.design.candidates, kPreviewCandidates);
    return s;
}

/**
 * The full analysis of a heavy design in place of its quick preview. When it failed (an
 * exception: the core reports its own errors, but memory can run out) the preview stays, marked
 * invalid with the reason, so nothing takes it for the answer asked for.
 */
void replacePreview(DesignAnalysis &shown, Result<DesignAnalysis> full)
{
    if (full) {
        shown = std::move(full).value();
        return;
    }
    shown.valid = false;
    shown.error = full.errorString();
    shown.operatingPoint.reset();
    shown.operatingPointError = shown.error;
}

std::vector<TrajectorySample> samplesOf(const Design &d, double theta0, double delta)
{
    if (!(std::isfinite(theta0) && std::isfinite(delta) && delta > 0))
        return {};
    auto r = sampleTrajectory(d, theta0, delta, delta / kSamplesPerStroke, 4 * kSamplesPerStroke);
    return r.ok() ? std::move(r).value() : std::vector<TrajectorySample>{};
}

} // namespace

QString DesignAnalysis::problem(AngleUnit unit) const
{
    if (!valid)
        return error;
    if (!stroke.feasible)
        return describeInfeasibility(reasonStroke.reason.isEmpty() ? stroke : reasonStroke, design, unit);
    return {};
}

QString describeInfeasibility(const Stroke &s, const Design &d, AngleUnit unit)
{
    // lupdate files these tr() calls of a free function under the namespace, "dextra": look
    // them up there, or they are never translated.
    const auto tr = [](const char *text) { return QCoreApplication::translate("dextra", text); };
    if (s.feasible)
        return {};
    // The paper solver's reasons speak of its steps; the exact solver's are rewritten in the
    // user's units from the numbers the core put into the stroke.
    if (d.solver == Solver::Exact) {
        const QString theta0 = units::angle(s.thetaA0, unit);
        switch (s.code) {
        case Infeasibility::TipInsidePulley:
            if (s.deltaThetaA > 0)
                return tr("The lever tip comes within %1 of the pulley rim during the stroke (needs more than %2).")
                    .arg(units::mm(s.minClearance, 2), units::mm(d.minClearance, 2));
            if (s.minClearance < 0)
                return tr("The lever tip is %1 inside the pulley at θ_A0 = %2: move the pulley or change R_A.")
                    .arg(units::mm(-s.minClearance, 2), theta0);
            return tr("The lever tip is %1 from the pulley rim at θ_A0 = %2 (needs more than %3).")
                .arg(units::mm(s.minClearance, 2), theta0, units::mm(d.minClearance, 2));
        case Infeasibility::PullUnreachable:
            if (s.deltaThetaA > 0)
                return tr("cos φ falls to %1 during the stroke: the pull is not monotone.")
                    .arg(units::number(s.cosPhiMin, 3));
            if (!(s.cosPhi0 > 0))
                return tr("cos φ0 is %1 at θ_A0 = %2: the lever does not pull the tendon from here.")
                    .arg(units::number(s.cosPhi0, 3), theta0);
            return tr("The target pull %1 is out of reach from θ_A0 = %2: at most %3 before cos φ reaches 0, the "
                      "tip meets the pulley or the stroke exceeds the max stroke %4.")
                .arg(units::mm(d.targetPull, 2), theta0, units::mm(s.pullLength, 2), units::angle(d.maxStroke, unit));
        case Infeasibility::ExitPointOutOfRange:
            return tr("The exit point leaves θ_B ∈ [%1, %2] during the stroke (θ_B from %3 to %4).")
                .arg(units::angle(-std::numbers::pi / 2, unit, 0), units::angle(0, unit, 0),
                     units::angle(s.thetaB0, unit), units::angle(s.thetaBEnd, unit));
        case Infeasibility::None:
        case Infeasibility::InvalidDesign:
        case Infeasibility::StartOutOfRange:
        case Infeasibility::SolverFailed:
            break;
        }
    }
    return s.reason.isEmpty() ? tr("The stroke is infeasible.") : s.reason;
}

QString describeAnalyticOptimum(const AnalyticOptimum &o, const Design &d, AngleUnit unit)
{
    using Binding = AnalyticOptimum::Binding;
    // lupdate files these tr() calls of a free function under the namespace, "dextra": look
    // them up there, or they are never translated.
    const auto tr = [](const char *text) { return QCoreApplication::translate("dextra", text); };
    const auto lines = [](const QString &first, const QString &second) { return first + QLatin1Char('\n') + second; };
    switch (o.binding) {
    case Binding::None:
        return lines(tr("Optimum: Δθ_A* = 2·asin(ΔL/2R_A) = %1").arg(units::angle(o.deltaThetaA, unit)),
                     tr("cos φ* %1 at both ends: depends on R_A only").arg(units::number(o.cosPhi, 4)));
    case Binding::StartAngleRange:
        return lines(tr("Optimum on a bound: start-angle range"),
                     (o.thetaA0 < d.thetaMin ? tr("θ_A0* %1 is below θ_min %2") : tr("θ_A0* %1 is above θ_max %2"))
                         .arg(units::angle(o.thetaA0, unit), units::angle(o.boundThetaA0, unit)));
    case Binding::ExitPointRange:
        return lines(tr("Optimum on a bound: exit point θ_B"),
                     o.thetaB < -std::numbers::pi / 2 || o.thetaB > 0
                         ? tr("θ_B* %1 is outside %2 … %3")
                               .arg(units::angle(o.thetaB, unit), units::angle(-std::numbers::pi / 2, unit, 0),
                                    units::angle(0, unit, 0))
                         : tr("θ_B leaves %1 … %2 during the stroke")
                               .arg(units::angle(-std::numbers::pi / 2, unit, 0), units::angle(0, unit, 0)));
    case Binding::Clearance:
        return lines(tr("Optimum on a bound: clearance"),
                     tr("tip %1 from the rim, needs more than %2")
                         .arg(units::mm(o.clearance, 2), units::mm(d.minClearance, 2)));
    case Binding::StrokeLimit:
        return lines(tr("Optimum on a bound: max stroke"),
                     tr("Δθ_A* %1 exceeds %2").arg(units::angle(o.deltaThetaA, unit), units::angle(d.maxStroke, unit)));
    case Binding::PullBeyondChord:
        return lines(tr("No optimum: ΔL is not below 2·R_A"),
                     tr("ΔL %1, 2·R_A %2").arg(units::mm(d.targetPull, 2), units::mm(2 * d.geometry.rA, 2)));
    case Binding::LeverReachesPastPulley:
        return lines(tr("No closed form: the lever reaches"), tr("past the pulley; the sweep's optimum stands"));
    case Binding::Infeasible:
        break;
    }
    return lines(tr("No closed-form optimum"), tr("for this design (see the stroke)"));
}

DesignAnalysis analyzeDesign(const DesignState &state, int curveSamples, const std::atomic_bool *cancel)
{
    DesignAnalysis a;
    const Design &d = state.document.design;
    a.design = d;
    a.manualStart = state.document.thetaA0.has_value();
    a.thetaA0 = state.document.thetaA0.value_or(d.thetaMin);
    if (!std::isfinite(a.thetaA0))
        a.thetaA0 = std::numbers::pi / 2;

    const Status valid = validateDesign(d);
    if (!valid.ok()) {
        a.error = valid.errorString();
    } else {
        SweepOptions options;
        // Fig. 5 draws a spread of about ten curves: for a fine grid, sample only those (below).
        options.curveSamples = d.candidates <= kCurvesForAll ? curveSamples : 0;
        options.cancel = cancel;
        Result<SweepResult> swept = sweep(d, options);
        if (!swept.ok()) {
            a.error = swept.errorString();
        } else {
            a.valid = true;
            a.sweep = std::move(swept).value();
            if (options.curveSamples == 0 && curveSamples > 1) {
                const int n = int(a.sweep.candidates.size());
                for (int k = 0; k < kCurveSpread && n > 0; ++k) {
                    SweepCandidate &c = a.sweep.candidates[size_t(k * (n - 1) / std::max(kCurveSpread - 1, 1))];
                    if (!c.stroke.feasible || !(c.stroke.deltaThetaA > 0))
                        continue;
                    auto samples = sampleTrajectory(d, c.stroke.thetaA0, c.stroke.deltaThetaA,
                                                    c.stroke.deltaThetaA / (curveSamples - 1) * (1 + 1e-9), curveSamples + 1);
                    if (!samples.ok() || int(samples->size()) != curveSamples)
                        continue;
                    for (const TrajectorySample &t : samples.value())
                        c.cosPhiCurve.push_back(t.pose.cosPhi);
                }
            }
        }
    }

    if (a.valid) {
        // The operating point's stroke (a chosen start angle, else the optimum) on the sweep above.
        if (Result<Stroke> shown = operatingStroke(state.document, {}, &a.sweep)) {
            a.stroke = *shown;
            a.thetaA0 = shown->thetaA0;
            if (auto op = operatingPointAt(state.document, a.stroke, !a.manualStart))
                a.operatingPoint = *op;
            else
                a.operatingPointError = op.errorString();
        } else {
            a.stroke = evaluateStroke(d, a.thetaA0);
            a.stroke.feasible = false;
            if (!a.sweep.reason.isEmpty())
                a.stroke.reason = a.sweep.reason;
            // The candidate the sweep's reason is about: its own numbers go into the message.
            for (const SweepCandidate &c : a.sweep.candidates) {
                if (c.stroke.reason == a.sweep.reason) {
                    a.reasonStroke = c.stroke;
                    break;
                }
            }
        }
        a.samples = samplesOf(d, a.thetaA0, a.stroke.deltaThetaA);
        if (a.manualStart && a.sweep.feasible())
            a.optimumSamples = samplesOf(d, a.sweep.best.thetaA0, a.sweep.best.deltaThetaA);
        else
            a.optimumSamples = a.samples;
    } else {
        a.stroke.reason = a.error;
    }
    a.startPose = evaluatePose(d.geometry, a.thetaA0);
    a.load = predictLoad(d, a.stroke, LoadOptions{kTensionSamples});
    return a;
}

namespace {

/// The work of a heavy design's full analysis, for a BackgroundJob.
auto fullAnalysis(DesignState state)
{
    return [state = std::move(state)](auto &run) {
        return analyzeDesign(state, DesignModel::kCurveSamples, run.cancelFlag());
    };
}

} // namespace

DesignModel::DesignModel(QObject *parent)
    : QObject(parent)
    , m_undoStack(new QUndoStack(this))
{
    connect(m_undoStack, &QUndoStack::cleanChanged, this, [this](bool clean) { Q_EMIT modifiedChanged(!clean); });
    m_job.onFinished([this](Result<DesignAnalysis> full) {
        replacePreview(m_analysis, std::move(full));
        Q_EMIT analysisChanged();
    });
    m_referenceJob.onFinished([this](Result<DesignAnalysis> full) {
        replacePreview(m_referenceAnalysis, std::move(full));
        Q_EMIT referenceChanged();
    });
    recompute();
}

DesignModel::~DesignModel()
{
    // QUndoStack's destructor clears the stack and emits indexChanged/cleanChanged; its
    // receivers (the main window, which owns this model) are already being destroyed.
    m_undoStack->blockSignals(true);
}

void DesignModel::apply(const DesignState &next, const QString &text, int id, bool mergeable)
{
    if (next == m_state) // also ends a drag that came back to where it started
        return;
    m_continuingEdit = mergeable;
    m_undoStack->push(new ChangeDesignCommand(this, m_state, next, text, id, mergeable));
    m_continuingEdit = false;
}

void DesignModel::finishEdit()
{
    Q_EMIT editFinished();
}

void DesignModel::applyDesign(const Design &design, const QString &text, int id, bool mergeable)
{
    DesignState next = m_state;
    next.document.design = design;
    apply(next, text, id, mergeable);
}

void DesignModel::resetDocument(const DesignDocument &doc, const QString &filePath)
{
    m_undoStack->clear();
    DesignState s;
    s.document = doc;
    setStateDirect(s);
    setFilePath(filePath);
    m_undoStack->setClean();
    Q_EMIT modifiedChanged(false);
}

void DesignModel::setFilePath(const QString &path)
{
    if (path == m_filePath)
        return;
    m_filePath = path;
    Q_EMIT filePathChanged(path);
}

bool DesignModel::isModified() const
{
    return !m_undoStack->isClean();
}

void DesignModel::markSaved()
{
    m_undoStack->setClean();
}

void DesignModel::setStateDirect(const DesignState &state)
{
    m_state = state;
    Q_EMIT stateChanged();
    recompute();
}

void DesignModel::recompute()
{
    if (!isHeavy(design())) {
        m_job.discard(); // a heavy run in flight is now stale
        m_analysis = analyzeDesign(m_state, kCurveSamples);
        Q_EMIT analysisChanged();
        return;
    }
    // Heavy: show the exact answer on a coarser grid at once, replace it when the full one arrives.
    m_analysis = analyzeDesign(previewOf(m_state), kCurveSamples);
    Q_EMIT analysisChanged();
    m_job.start(fullAnalysis(m_state));
}

void DesignModel::pinReference()
{
    m_reference = m_state;
    m_referenceAnalysis = analyzeDesign(isHeavy(design()) ? previewOf(m_state) : m_state, kCurveSamples);
    Q_EMIT referenceChanged();
    if (isHeavy(design())) // the full numbers follow from a worker
        m_referenceJob.start(fullAnalysis(m_state));
    else
        m_referenceJob.discard();
}

void DesignModel::clearReference()
{
    m_referenceJob.discard();
    m_reference.reset();
    m_referenceAnalysis = {};
    Q_EMIT referenceChanged();
}

} // namespace dextra
