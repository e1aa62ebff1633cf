// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "common/backgroundjob.h"

#include "dextra/design/designoptimizer.h"

#include <QObject>

class QThread;

namespace dextra {

/// What a run of optimizeDesign() gave: a result, or the core's error message.
struct OptimizationOutcome
{
    bool ok = false;
    QString error;
    DesignOptimizationResult result;
};

/**
 * Runs the core's optimizeDesign() as a BackgroundJob so the GUI stays live. Inputs are copied;
 * progress comes back as signals at most every ~30 ms; cancel() sets the flag that the core's
 * progress callback reads, so the run stops after the current evaluation. The destructor
 * cancels and waits. Owned and used on the GUI thread.
 */
class OptimizationRunner : public QObject
{
    Q_OBJECT

public:
    explicit OptimizationRunner(QObject *parent = nullptr);

    /// False if a run is already going.
    bool start(const Design &design, const DesignOptimizationSpec &spec);
    void cancel() { m_job.cancel(); }
    bool isRunning() const { return m_job.isRunning(); }
    /// The thread the last run's evaluations ran on (tests check it is not the GUI thread).
    QThread *lastWorkerThread() const { return m_job.lastWorkerThread(); }

Q_SIGNALS:
    void progress(int evaluation, int maxEvaluations, double bestCost, bool haveFeasible);
    void finished(const dextra::OptimizationOutcome &outcome);

private:
    BackgroundJob<DesignOptimizationResult, DesignOptimizationProgress> m_job;
};

} // namespace dextra

Q_DECLARE_METATYPE(dextra::OptimizationOutcome)
