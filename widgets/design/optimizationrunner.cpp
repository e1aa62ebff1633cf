// SPDX-License-Identifier: GPL-3.0-or-later
#include "design/optimizationrunner.h"

namespace dextra {

OptimizationRunner::OptimizationRunner(QObject *parent)
    : QObject(parent)
{
    m_job.onProgress([this](const DesignOptimizationProgress &p) {
        Q_EMIT progress(p.evaluation, p.maxEvaluations, p.bestCost, p.haveFeasible);
    });
    m_job.onFinished([this](Result<DesignOptimizationResult> r) {
        Q_EMIT finished(outcomeOf(std::move(r), &OptimizationOutcome::result));
    });
}

bool OptimizationRunner::start(const Design &design, const DesignOptimizationSpec &spec)
{
    if (m_job.isRunning())
        return false;
    m_job.start([design, spec](auto &run) {
        Result<DesignOptimizationResult> r = optimizeDesign(design, spec, [&run](const DesignOptimizationProgress &p) {
            run.progress(p);
            return !run.isCancelled();
        });
        if (r.ok() && run.isCancelled())
            r.value().cancelled = true;
        return r;
    });
    return true;
}

} // namespace dextra
