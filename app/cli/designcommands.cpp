// SPDX-License-Identifier: GPL-3.0-or-later
// The design subcommands of dextra-cli: simulate, sweep, optimize, optimize-design, pareto, compare, export.
#include "cli.h"
#include "json.h"
#include "options.h"
#include "toolexport.h"

#include "dextra/formats/file.h"
#include "dextra/design/compare.h"
#include "dextra/design/designoptimizer.h"
#include "dextra/design/exports.h"
#include "dextra/design/operatingpoint.h"
#include "dextra/design/pareto.h"
#include "dextra/design/papersolver.h"
#include "dextra/design/loadprediction.h"
#include "dextra/common/servounits.h"
#include "dextra/design/servolibrary.h"
#include "dextra/design/stroke.h"
#include "dextra/design/sweep.h"

namespace dextra::cli {

namespace {

const QString kCandidates = QStringLiteral("candidates");
const QString kSolver = QStringLiteral("solver");
const QString kStep = QStringLiteral("step");
const QString kTheta0 = QStringLiteral("theta0");
const QString kCsv = QStringLiteral("csv");
const QString kOut = QStringLiteral("out");

const QString kServo = QStringLiteral("servo");
const QString kVoltage = QStringLiteral("voltage");
const QString kFingers = QStringLiteral("fingers");
const QString kFriction = QStringLiteral("friction");

/// The load model's per-run overrides of the design file's "servo" and "load".
void addLoadOptions(QCommandLineParser &p)
{
    p.addOption({kServo, QStringLiteral("Servo model: %1.").arg(servoModels().join(QStringLiteral(", "))), QStringLiteral("MODEL")});
    p.addOption({kVoltage, QStringLiteral("Servo supply voltage (V)."), QStringLiteral("V")});
    p.addOption({kFingers, QStringLiteral("Finger load: single (the paper's one finger), motor1 (index + middle) or motor2 (ring + little + thumb)."),
                 QStringLiteral("single|motor1|motor2")});
    p.addOption({kFriction, QStringLiteral("Capstan friction μ of the tendon over the pulley."), QStringLiteral("MU")});
}

std::optional<int> applyLoadOptions(const QCommandLineParser &p, Design &d)
{
    if (p.isSet(kServo))
        d.servoModel = p.value(kServo);
    if (p.isSet(kVoltage)) {
        auto v = doubleOption(p, kVoltage);
        if (!v)
            return ExitUsage;
        d.supplyVoltage = *v;
    }
    if (const auto spec = servoSpec(d.servoModel, d.supplyVoltage); !spec)
        return fail(ExitUsage, QStringLiteral("--%1: %2").arg(p.isSet(kVoltage) ? kVoltage : kServo, spec.errorString()));
    if (p.isSet(kFingers)) {
        const QString f = p.value(kFingers);
        const double friction = d.load.friction;
        if (f == QLatin1String("single"))
            d.load = FingerLoad::singleFinger();
        else if (f == QLatin1String("motor1"))
            d.load = FingerLoad::builtHandMotor(0);
        else if (f == QLatin1String("motor2"))
            d.load = FingerLoad::builtHandMotor(1);
        else
            return fail(ExitUsage, QStringLiteral("--fingers: expected single, motor1 or motor2, got '%1'").arg(f));
        d.load.friction = friction;
    }
    if (p.isSet(kFriction)) {
        auto mu = doubleOption(p, kFriction);
        if (!mu)
            return ExitUsage;
        d.load.friction = *mu;
        if (Status st = d.load.validate(); !st)
            return fail(ExitUsage, QStringLiteral("--friction: %1").arg(st.errorString()));
    }
    return std::nullopt;
}

void addSolverOptions(QCommandLineParser &p)
{
    addLoadOptions(p);
    p.addOption({kCandidates, QStringLiteral("Start-angle candidates of the grid."), QStringLiteral("K")});
    p.addOption({kSolver, QStringLiteral("Roll-out solver: exact (default) or paper."), QStringLiteral("exact|paper")});
    p.addOption({kStep, QStringLiteral("Step δθ_A of the paper solver (rad)."), QStringLiteral("RAD")});
}

/// Applies --candidates/--solver/--step to the design; returns an exit code on a bad value.
std::optional<int> applySolverOptions(const QCommandLineParser &p, Design &d)
{
    if (auto code = applyLoadOptions(p, d))
        return code;
    if (p.isSet(kCandidates)) {
        auto k = intOption(p, kCandidates, DesignLimits::minCandidates, DesignLimits::maxCandidates);
        if (!k)
            return ExitUsage;
        d.candidates = *k;
    }
    if (p.isSet(kSolver)) {
        auto s = solverFromName(p.value(kSolver));
        if (!s)
            return fail(ExitUsage, QStringLiteral("--solver: expected exact or paper, got '%1'").arg(p.value(kSolver)));
        d.solver = *s;
    }
    if (p.isSet(kStep)) {
        auto step = doubleOption(p, kStep);
        if (!step)
            return ExitUsage;
        if (*step < DesignLimits::minStep || *step > DesignLimits::maxStep)
            return fail(ExitUsage, QStringLiteral("--step: must be in [%1, %2] rad, got %3")
                                       .arg(DesignLimits::minStep).arg(DesignLimits::maxStep).arg(*step));
        d.step = *step;
    }
    return std::nullopt;
}

/// The servo side of a stroke: the load-aware prediction (loadprediction.h) and each motor's
/// poses on it, as the hand goes to them (motorPoses(), with the firmware's over-flex); a pose
/// outside the motor's soft limits is given as the error that refuses it.
void addServoPrediction(QJsonObject &o, const DesignDocument &doc, const Stroke &s)
{
    const LoadPrediction load = predictLoad(doc.design, s);
    o.insert(QStringLiteral("servo"), QJsonObject{{QStringLiteral("model"), doc.design.servoModel},
                                                  {QStringLiteral("voltage_v"), number(doc.design.supplyVoltage)}});
    addLoadPrediction(o, load);
    QJsonArray motors;
    for (const MotorCalibration &c : handMotors(doc)) {
        QJsonObject m{{QStringLiteral("id"), c.id}};
        if (auto pose = motorPoses(c, s, kDefaultOverFlex)) {
            m.insert(QStringLiteral("extension_step"), pose->extension);
            m.insert(QStringLiteral("flexion_step"), pose->flexion);
            m.insert(QStringLiteral("over_flex_rad"), number(kDefaultOverFlex));
        } else {
            m.insert(QStringLiteral("error"), pose.errorString());
        }
        motors.append(m);
    }
    o.insert(QStringLiteral("motors"), motors);
}

/// Loads FILE (the first positional) and applies solver overrides.
std::optional<DesignDocument> loadWithOptions(const QCommandLineParser &p, int *exitCode)
{
    std::optional<DesignDocument> doc = loadPositionalDesign(p, exitCode);
    if (!doc)
        return std::nullopt;
    if (auto code = applySolverOptions(p, doc->design)) {
        *exitCode = *code;
        return std::nullopt;
    }
    if (Status valid = validateDesign(doc->design); !valid) {
        *exitCode = fail(ExitInvalid, valid.errorString());
        return std::nullopt;
    }
    return doc;
}

/// Parses the command line (help included) and loads its one design file with the solver
/// overrides; std::nullopt with *exitCode set, after printing why, when either stops the command.
std::optional<DesignDocument> parseAndLoad(QCommandLineParser &p, const QStringList &args, int *exitCode)
{
    if (auto code = parseOrExit(p, args, QStringLiteral("FILE.json"))) {
        *exitCode = *code;
        return std::nullopt;
    }
    return loadWithOptions(p, exitCode);
}

/// The operating point's overrides from --theta0 X (when the command has it and it is set);
/// nullopt after a usage error.
std::optional<OperatingPointOverrides> overridesFromOptions(const QCommandLineParser &p)
{
    OperatingPointOverrides o;
    if (p.optionNames().contains(kTheta0) && p.isSet(kTheta0)) {
        auto theta0 = doubleOption(p, kTheta0);
        if (!theta0)
            return std::nullopt;
        o.thetaA0 = *theta0;
    }
    return o;
}

/// The operating point's stroke: --theta0 X, else the file's theta_a0, else the sweep's optimum.
/// Prints why and sets *exitCode when it is not feasible.
std::optional<Stroke> chosenStroke(const QCommandLineParser &p, const DesignDocument &doc, int *exitCode)
{
    const auto overrides = overridesFromOptions(p);
    if (!overrides) {
        *exitCode = ExitUsage;
        return std::nullopt;
    }
    Result<Stroke> s = operatingStroke(doc, *overrides);
    if (!s) {
        *exitCode = fail(ExitInvalid, s.errorString());
        return std::nullopt;
    }
    if (!s->feasible) {
        *exitCode = fail(ExitInvalid, s->reason);
        return std::nullopt;
    }
    return s.value();
}

int runOptimize(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral("Optimal start angle and stroke of a design (paper Sec. III-B)."));
    addSolverOptions(p);
    p.addOption({kTheta0, QStringLiteral("Evaluate this one start angle instead of sweeping (rad)."), QStringLiteral("X")});
    p.addOption({QStringLiteral("no-refine"), QStringLiteral("Skip the continuous refinement after the grid.")});
    int code = ExitOk;
    auto doc = parseAndLoad(p, args, &code);
    if (!doc)
        return code;
    const Design &d = doc->design;
    QJsonObject out;
    Stroke best;
    if (p.isSet(kTheta0) && d.solver == Solver::Paper) {
        // One start angle with the paper solver: also report its deviation from the exact stroke.
        auto theta0 = doubleOption(p, kTheta0);
        if (!theta0)
            return ExitUsage;
        const PaperStroke paper = evaluatePaperStroke(d, *theta0);
        if (!paper.stroke.feasible)
            return fail(ExitInvalid, paper.stroke.reason);
        best = paper.stroke;
        out = strokeJson(best);
        out.insert(QStringLiteral("paper_steps"), paper.steps);
        out.insert(QStringLiteral("tangent_fallbacks"), paper.tangentFallbacks);
        out.insert(QStringLiteral("exact_delta_theta_a"), number(paper.exact.deltaThetaA));
        out.insert(QStringLiteral("delta_theta_a_error"), number(paper.deltaThetaAError));
        out.insert(QStringLiteral("cost_j_error"), number(paper.costJError));
        out.insert(QStringLiteral("pull_error"), number(paper.pullError));
        out.insert(QStringLiteral("max_theta_b_drift"), number(paper.maxThetaBDrift));
    } else if (p.isSet(kTheta0)) {
        auto stroke = chosenStroke(p, *doc, &code);
        if (!stroke)
            return code;
        best = *stroke;
        out = strokeJson(best);
    } else {
        SweepOptions options;
        options.refine = !p.isSet(QStringLiteral("no-refine"));
        Result<SweepResult> r = sweep(d, options);
        if (!r)
            return fail(ExitInvalid, r.errorString());
        if (!r->feasible())
            return fail(ExitInvalid, QStringLiteral("no feasible start angle: %1").arg(r->reason));
        best = r->best;
        out = strokeJson(best);
        const Stroke &grid = r->candidates[size_t(r->bestIndex)].stroke;
        out.insert(QStringLiteral("grid_theta_a0"), number(grid.thetaA0));
        out.insert(QStringLiteral("grid_cost_j"), number(grid.costJ));
        out.insert(QStringLiteral("refined"), r->refined);
        out.insert(QStringLiteral("refined_from_analytic"), r->refinedFromAnalytic);
        out.insert(QStringLiteral("analytic_optimum"), analyticJson(r->analytic));
        out.insert(QStringLiteral("refine_evaluations"), r->refineEvaluations);
        int feasibleCount = 0;
        for (const SweepCandidate &c : r->candidates)
            feasibleCount += c.stroke.feasible ? 1 : 0;
        out.insert(QStringLiteral("feasible_candidates"), feasibleCount);
    }
    out.insert(QStringLiteral("solver"), solverName(d.solver));
    out.insert(QStringLiteral("candidates"), d.candidates);
    addServoPrediction(out, *doc, best);
    printJson(out);
    return ExitOk;
}

int runSweep(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral("Every start-angle candidate of the grid (the data of Fig. 5)."));
    addSolverOptions(p);
    p.addOption({kCsv, QStringLiteral("Print a CSV table instead of JSON.")});
    p.addOption({QStringLiteral("curve-samples"), QStringLiteral("cos φ samples per candidate in the JSON (default 0)."),
                 QStringLiteral("N"), QStringLiteral("0")});
    int code = ExitOk;
    auto doc = parseAndLoad(p, args, &code);
    if (!doc)
        return code;
    auto samples = intOption(p, QStringLiteral("curve-samples"), 0, 10000);
    if (!samples)
        return ExitUsage;
    SweepOptions options;
    options.curveSamples = *samples;
    Result<SweepResult> r = sweep(doc->design, options);
    if (!r)
        return fail(ExitInvalid, r.errorString());
    if (p.isSet(kCsv)) {
        printText(sweepCsv(r.value()));
    } else {
        QJsonArray list;
        for (const SweepCandidate &c : r->candidates) {
            QJsonObject o = strokeJson(c.stroke);
            if (!c.cosPhiCurve.empty()) {
                QJsonArray curve;
                for (double v : c.cosPhiCurve)
                    curve.append(number(v));
                o.insert(QStringLiteral("cos_phi_curve"), curve);
            }
            list.append(o);
        }
        QJsonObject out{{QStringLiteral("solver"), solverName(doc->design.solver)},
                        {QStringLiteral("best_index"), r->bestIndex},
                        {QStringLiteral("candidates"), list}};
        if (r->feasible())
            out.insert(QStringLiteral("best"), strokeJson(r->best));
        printJson(out);
    }
    if (!r->feasible())
        return fail(ExitInvalid, QStringLiteral("no feasible start angle: %1").arg(r->reason));
    return ExitOk;
}

int runSimulate(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral("The stroke sampled along θ_A: tip, exit point, pull, cos φ."));
    addSolverOptions(p);
    p.addOption({kTheta0, QStringLiteral("Start angle (rad); default: the optimum."), QStringLiteral("X")});
    p.addOption({QStringLiteral("sample-step"), QStringLiteral("Sampling step of the trajectory (rad, default 0.01)."),
                 QStringLiteral("RAD"), QStringLiteral("0.01")});
    p.addOption({kCsv, QStringLiteral("Print a CSV table instead of JSON.")});
    int code = ExitOk;
    auto doc = parseAndLoad(p, args, &code);
    if (!doc)
        return code;
    auto sampleStep = doubleOption(p, QStringLiteral("sample-step"));
    if (!sampleStep)
        return ExitUsage;
    if (!(*sampleStep >= 1e-6))
        return fail(ExitUsage, QStringLiteral("--sample-step: must be ≥ 1e-6 rad, got %1").arg(*sampleStep));
    auto stroke = chosenStroke(p, *doc, &code);
    if (!stroke)
        return code;
    auto samples = sampleTrajectory(doc->design, stroke->thetaA0, stroke->deltaThetaA, *sampleStep);
    if (!samples)
        return fail(ExitUsage, samples.errorString());
    if (p.isSet(kCsv)) {
        printText(trajectoryCsv(doc->design, *stroke, samples.value()));
        return ExitOk;
    }
    QJsonArray rows;
    for (const TrajectorySample &s : samples.value()) {
        rows.append(QJsonObject{{QStringLiteral("delta_theta_a"), number(s.deltaThetaA)},
                                {QStringLiteral("theta_a"), number(s.pose.thetaA)},
                                {QStringLiteral("tip"), QJsonArray{number(s.pose.tip.x()), number(s.pose.tip.y())}},
                                {QStringLiteral("exit"), QJsonArray{number(s.pose.exit.x()), number(s.pose.exit.y())}},
                                {QStringLiteral("theta_b"), number(s.pose.thetaB)},
                                {QStringLiteral("pulled"), number(s.pulled)},
                                {QStringLiteral("cos_phi"), number(s.pose.cosPhi)}});
    }
    QJsonObject out{{QStringLiteral("stroke"), strokeJson(*stroke)}, {QStringLiteral("samples"), rows}};
    addServoPrediction(out, *doc, *stroke);
    printJson(out);
    return ExitOk;
}

/// Parses repeated --bound NAME=LO:HI into the spec; returns an exit code on a bad value.
std::optional<int> applyBounds(const QStringList &bounds, DesignOptimizationSpec &spec)
{
    for (const QString &b : bounds) {
        const int eq = b.indexOf(QLatin1Char('='));
        const int colon = b.indexOf(QLatin1Char(':'), eq + 1);
        auto var = eq > 0 ? variableFromName(b.left(eq)) : std::nullopt;
        bool okLo = false, okHi = false;
        const double lo = colon > eq ? b.mid(eq + 1, colon - eq - 1).toDouble(&okLo) : 0;
        const double hi = colon > eq ? b.mid(colon + 1).toDouble(&okHi) : 0;
        if (!var || !okLo || !okHi || !std::isfinite(lo) || !std::isfinite(hi))
            return fail(ExitUsage, QStringLiteral("--bound: expected NAME=LOWER:UPPER with NAME one of R_A, R_B, H, L "
                                                  "(metres), got '%1'").arg(b));
        VariableSpec &v = spec.variables[size_t(*var)];
        v.lower = lo;
        v.upper = hi;
    }
    return std::nullopt;
}

/// The options optimize-design and pareto share: what varies within which bounds, the
/// constraints and the NLopt settings.
void addDesignSpecOptions(QCommandLineParser &p, const QString &defaultVary, int defaultEvaluations)
{
    addSolverOptions(p);
    p.addOption({QStringLiteral("vary"), QStringLiteral("Comma-separated parameters to vary (default %1).").arg(defaultVary),
                 QStringLiteral("LIST"), defaultVary});
    p.addOption({QStringLiteral("bound"), QStringLiteral("Bounds of one parameter, metres (repeatable; default ±50 %)."),
                 QStringLiteral("NAME=LO:HI")});
    p.addOption({QStringLiteral("min-cos-phi"), QStringLiteral("cos φ along the whole stroke ≥ this (default 0.95)."),
                 QStringLiteral("C"), QStringLiteral("0.95")});
    p.addOption({QStringLiteral("max-stroke"), QStringLiteral("Δθ_A ≤ this (rad, default 1.0)."), QStringLiteral("RAD"),
                 QStringLiteral("1.0")});
    p.addOption({QStringLiteral("min-clearance"), QStringLiteral("Tip–pulley clearance ≥ this (m, default 0.002)."),
                 QStringLiteral("M"), QStringLiteral("0.002")});
    p.addOption({QStringLiteral("algorithm"), QStringLiteral("NLopt algorithm: %1.").arg(designAlgorithms().join(QStringLiteral(", "))),
                 QStringLiteral("NAME"), QStringLiteral("cobyla")});
    p.addOption({QStringLiteral("max-evals"), QStringLiteral("Evaluation budget of each optimisation (default %1).")
                                                  .arg(defaultEvaluations),
                 QStringLiteral("N"), QString::number(defaultEvaluations)});
}

/// The spec from the options of addDesignSpecOptions(); an exit code after a usage error.
std::optional<int> designSpecFromOptions(const QCommandLineParser &p, const Design &d, DesignOptimizationSpec &spec)
{
    std::vector<DesignVariable> vary;
    for (const QString &name : p.value(QStringLiteral("vary")).split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        auto v = variableFromName(name.trimmed());
        if (!v)
            return fail(ExitUsage, QStringLiteral("--vary: unknown parameter '%1' (one of R_A, R_B, H, L)").arg(name));
        vary.push_back(*v);
    }
    spec = DesignOptimizationSpec{};
    for (DesignVariable v : vary) {
        const DesignOptimizationSpec around = DesignOptimizationSpec::around(d.geometry, {v});
        spec.variables[size_t(v)] = around.variables[size_t(v)];
    }
    if (auto c = applyBounds(p.values(QStringLiteral("bound")), spec))
        return *c;
    auto minCos = doubleOption(p, QStringLiteral("min-cos-phi"));
    auto maxStroke = doubleOption(p, QStringLiteral("max-stroke"));
    auto clearance = doubleOption(p, QStringLiteral("min-clearance"));
    auto evals = intOption(p, QStringLiteral("max-evals"), 1, 1000000);
    if (!minCos || !maxStroke || !clearance || !evals)
        return ExitUsage;
    spec.minCosPhi = *minCos;
    spec.maxStroke = *maxStroke;
    spec.minClearance = *clearance;
    spec.maxEvaluations = *evals;
    spec.algorithm = p.value(QStringLiteral("algorithm"));
    return std::nullopt;
}

/// A design's numbers for every objective at its stroke: the load prediction and footprint.
void addObjectiveNumbers(QJsonObject &o, const Design &d, const Stroke &s, const LoadPrediction &load)
{
    addLoadPrediction(o, load);
    o.insert(QStringLiteral("footprint_m2"), number(footprintArea(d.geometry, s.thetaA0, s.deltaThetaA)));
}

int runOptimizeDesign(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral("Optimise R_A, R_B, H, L (any subset) for the least optimal cost J, "
                                               "the shortest stroke time, the largest force margin or the smallest "
                                               "footprint."));
    addDesignSpecOptions(p, QStringLiteral("R_A,H,L"), 400);
    p.addOption({QStringLiteral("objective"),
                 QStringLiteral("What to optimise: %1 (default J).").arg(designObjectives().join(QLatin1Char('|'))),
                 QStringLiteral("NAME"), QStringLiteral("J")});
    p.addOption({QStringLiteral("min-force-margin"),
                 QStringLiteral("Force margin along the stroke ≥ this (default: none); the finger must close."),
                 QStringLiteral("M")});
    p.addOption({kOut, QStringLiteral("Save the optimised design to this file."), QStringLiteral("FILE.json")});
    int code = ExitOk;
    auto doc = parseAndLoad(p, args, &code);
    if (!doc)
        return code;

    DesignOptimizationSpec spec;
    if (auto c = designSpecFromOptions(p, doc->design, spec))
        return *c;
    const auto objective = objectiveFromName(p.value(QStringLiteral("objective")));
    if (!objective)
        return fail(ExitUsage, QStringLiteral("--objective: expected one of %1, got '%2'")
                                   .arg(designObjectives().join(QStringLiteral(", ")), p.value(QStringLiteral("objective"))));
    spec.objective = *objective;
    if (p.isSet(QStringLiteral("min-force-margin"))) {
        auto margin = doubleOption(p, QStringLiteral("min-force-margin"));
        if (!margin)
            return ExitUsage;
        spec.minForceMargin = *margin;
    }

    Result<DesignOptimizationResult> r = optimizeDesign(doc->design, spec);
    if (!r)
        return fail(ExitUsage, r.errorString());
    QJsonObject initial = geometryJson(r->initial.geometry);
    initial.insert(QStringLiteral("stroke"), strokeJson(r->initialStroke));
    addObjectiveNumbers(initial, r->initial, r->initialStroke, r->initialLoad);
    initial.insert(QStringLiteral("objective_value"), number(r->initialObjectiveValue));
    QJsonObject optimized = geometryJson(r->optimized.geometry);
    optimized.insert(QStringLiteral("stroke"), strokeJson(r->stroke));
    addObjectiveNumbers(optimized, r->optimized, r->stroke, r->load);
    optimized.insert(QStringLiteral("objective_value"), number(r->objectiveValue));
    const QJsonObject out{{QStringLiteral("algorithm"), r->algorithm},
                          {QStringLiteral("objective"), objectiveName(r->objective)},
                          {QStringLiteral("evaluations"), r->evaluations},
                          {QStringLiteral("feasible"), r->feasible},
                          {QStringLiteral("message"), r->message},
                          {QStringLiteral("initial"), initial},
                          {QStringLiteral("optimized"), optimized}};
    if (!r->feasible)
        return fail(ExitInvalid, QStringLiteral("no design met the constraints: %1").arg(r->message));
    if (p.isSet(kOut)) {
        DesignDocument saved = *doc;
        saved.design.geometry = r->optimized.geometry;
        if (Status s = saveDesignDocument(saved, p.value(kOut)); !s)
            return fail(ExitInvalid, s.errorString());
    }
    printJson(out);
    return ExitOk;
}

int runPareto(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral("The Pareto front of stroke time against force margin over the varied "
                                               "parameters (ε-constraints: least time with margin ≥ ε)."));
    // 150 evaluations per run: COBYLA converges on two variables in about 60, and a front
    // runs `points` of them.
    addDesignSpecOptions(p, QStringLiteral("R_A,H"), 150);
    p.addOption({QStringLiteral("points"), QStringLiteral("Optimisations along the front, its two ends included "
                                                          "(default 9)."),
                 QStringLiteral("N"), QStringLiteral("9")});
    p.addOption({kCsv, QStringLiteral("Print a CSV table (one row per point) instead of JSON.")});
    int code = ExitOk;
    auto doc = parseAndLoad(p, args, &code);
    if (!doc)
        return code;
    ParetoSpec spec;
    if (auto c = designSpecFromOptions(p, doc->design, spec.base))
        return *c;
    auto points = intOption(p, QStringLiteral("points"), 2, 200);
    if (!points)
        return ExitUsage;
    spec.points = *points;

    Result<ParetoFront> f = paretoFront(doc->design, spec);
    if (!f)
        return fail(ExitUsage, f.errorString());
    if (f->points.empty())
        return fail(ExitInvalid, QStringLiteral("no Pareto front: %1").arg(f->message));
    std::vector<DesignVariable> varied;
    for (int i = 0; i < kDesignVariableCount; ++i)
        if (spec.base.variables[size_t(i)].vary)
            varied.push_back(DesignVariable(i));
    if (p.isSet(kCsv)) {
        QByteArray csv;
        for (DesignVariable v : varied)
            csv += variableName(v).toUtf8() + "_m,";
        csv += "stroke_time_s,force_margin_min,cost_j,theta_a0_rad,delta_theta_a_rad,flexion_time_s,footprint_m2\n";
        const auto num = [](double v) { return QByteArray::number(v, 'g', 17); };
        for (const ParetoPoint &pt : f->points) {
            for (DesignVariable v : varied)
                csv += num(variableValue(pt.design.geometry, v)) + ',';
            csv += num(pt.strokeTime) + ',' + num(pt.forceMargin) + ',' + num(pt.costJ) + ',' + num(pt.stroke.thetaA0)
                   + ',' + num(pt.stroke.deltaThetaA) + ',' + num(pt.load.flexionTime) + ','
                   + num(footprintArea(pt.design.geometry, pt.stroke.thetaA0, pt.stroke.deltaThetaA)) + '\n';
        }
        printText(csv);
        return ExitOk;
    }
    QJsonArray rows;
    for (const ParetoPoint &pt : f->points) {
        QJsonObject row = geometryJson(pt.design.geometry);
        row.insert(QStringLiteral("stroke"), strokeJson(pt.stroke));
        addObjectiveNumbers(row, pt.design, pt.stroke, pt.load);
        row.insert(QStringLiteral("cost_j"), number(pt.costJ));
        rows.append(row);
    }
    QJsonArray variedNames;
    for (DesignVariable v : varied)
        variedNames.append(variableName(v));
    printJson({{QStringLiteral("vary"), variedNames},
               {QStringLiteral("runs"), f->runs},
               {QStringLiteral("evaluations"), f->evaluations},
               {QStringLiteral("dominated"), f->dominated},
               {QStringLiteral("message"), f->message},
               {QStringLiteral("points"), rows}});
    return ExitOk;
}

int runCompare(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral("Compare two designs (Fig. 7 / Table IV): optimal strokes and ratios."));
    p.addOption({QStringLiteral("match-cos-phi0"),
                 QStringLiteral("Compare the strokes that start at this cos φ0 instead of the optima."), QStringLiteral("C")});
    p.addOption({kCsv, QStringLiteral("Print a CSV table instead of JSON.")});
    if (auto code = parseOrExit(p, args, QStringLiteral("REFERENCE.json CANDIDATE.json")))
        return *code;
    const QStringList files = p.positionalArguments();
    if (files.size() != 2)
        return fail(ExitUsage, QStringLiteral("expected two design files, got %1").arg(files.size()));
    int code = ExitOk;
    auto ref = loadOrFail(files.at(0), &code);
    if (!ref)
        return code;
    auto cand = loadOrFail(files.at(1), &code);
    if (!cand)
        return code;
    std::optional<double> match;
    if (p.isSet(QStringLiteral("match-cos-phi0"))) {
        match = doubleOption(p, QStringLiteral("match-cos-phi0"));
        if (!match)
            return ExitUsage;
    }
    Result<DesignComparison> c = compareDesigns(ref->design, cand->design, match);
    if (!c)
        return fail(ExitInvalid, c.errorString());
    if (p.isSet(kCsv)) {
        QByteArray csv = "design,R_A_m,theta_a0_rad,cos_phi0,delta_theta_a_rad,cost_j,R_A_scale,delta_theta_a_scale\n";
        const auto row = [&](const char *name, const Design &d, const Stroke &s, double rScale, double dScale) {
            csv += QStringLiteral("%1,%2,%3,%4,%5,%6,%7,%8\n")
                       .arg(QLatin1String(name)).arg(d.geometry.rA, 0, 'g', 10).arg(s.thetaA0, 0, 'g', 10)
                       .arg(s.cosPhi0, 0, 'g', 10).arg(s.deltaThetaA, 0, 'g', 10).arg(s.costJ, 0, 'g', 10)
                       .arg(rScale, 0, 'g', 6).arg(dScale, 0, 'g', 6).toUtf8();
        };
        row("reference", ref->design, c->reference, 1, 1);
        row("candidate", cand->design, c->candidate, c->rARatio, c->deltaThetaARatio);
        printText(csv);
        return ExitOk;
    }
    QJsonObject r = geometryJson(ref->design.geometry);
    r.insert(QStringLiteral("stroke"), strokeJson(c->reference));
    QJsonObject k = geometryJson(cand->design.geometry);
    k.insert(QStringLiteral("stroke"), strokeJson(c->candidate));
    printJson({{QStringLiteral("reference"), r},
               {QStringLiteral("candidate"), k},
               {QStringLiteral("r_a_ratio"), number(c->rARatio)},
               {QStringLiteral("delta_theta_a_ratio"), number(c->deltaThetaARatio)},
               {QStringLiteral("cos_phi0_difference"), number(c->cosPhi0Difference)},
               {QStringLiteral("cost_j_ratio"), number(c->costJRatio)}});
    return ExitOk;
}

int runExport(const QStringList &args)
{
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral("Write a design's parameter set, trajectory, sweep or firmware header."));
    addSolverOptions(p);
    p.addOption({QStringLiteral("format"),
                 QStringLiteral("json, trajectory-csv, sweep-csv, firmware, or for other tools: %1.")
                     .arg(toolExportFormats().join(QStringLiteral(", "))),
                 QStringLiteral("FORMAT")});
    p.addOption({kOut, QStringLiteral("Output file (written atomically); default: stdout."), QStringLiteral("PATH")});
    p.addOption({kTheta0, QStringLiteral("Start angle for trajectory/firmware (rad); default: the file's theta_a0, else the optimum."),
                 QStringLiteral("X")});
    p.addOption({QStringLiteral("sample-step"), QStringLiteral("Trajectory sampling step (rad, default 0.01)."),
                 QStringLiteral("RAD"), QStringLiteral("0.01")});
    p.addOption({QStringLiteral("over-flex"), QStringLiteral("Firmware over-flex beyond Δθ_A (rad, default 0.15)."),
                 QStringLiteral("RAD"), QStringLiteral("0.15")});
    if (auto code = parseOrExit(p, args, QStringLiteral("FILE.json")))
        return *code;
    const QString format = p.value(QStringLiteral("format"));
    const QStringList formats = QStringList{QStringLiteral("json"), QStringLiteral("trajectory-csv"),
                                            QStringLiteral("sweep-csv"), QStringLiteral("firmware")}
                                + toolExportFormats();
    if (!formats.contains(format))
        return fail(ExitUsage, QStringLiteral("--format: expected one of %1, got '%2'")
                                   .arg(formats.join(QStringLiteral(", ")), format));
    int code = ExitOk;
    auto doc = loadWithOptions(p, &code);
    if (!doc)
        return code;

    QByteArray bytes;
    if (toolExportFormats().contains(format)) {
        std::optional<Stroke> stroke;
        if (toolExportNeedsStroke(format) && !(stroke = chosenStroke(p, *doc, &code)))
            return code;
        Result<QByteArray> r = toolExport(format, *doc, designNameOf(p.positionalArguments().constFirst()),
                                          stroke ? &*stroke : nullptr);
        if (!r)
            return fail(ExitInvalid, r.errorString());
        bytes = r.value();
    } else if (format == QLatin1String("json")) {
        bytes = serializeDesignDocument(*doc);
    } else if (format == QLatin1String("sweep-csv")) {
        Result<SweepResult> r = sweep(doc->design);
        if (!r)
            return fail(ExitInvalid, r.errorString());
        bytes = sweepCsv(r.value());
    } else {
        auto stroke = chosenStroke(p, *doc, &code);
        if (!stroke)
            return code;
        if (format == QLatin1String("trajectory-csv")) {
            auto step = doubleOption(p, QStringLiteral("sample-step"));
            if (!step)
                return ExitUsage;
            auto samples = sampleTrajectory(doc->design, stroke->thetaA0, stroke->deltaThetaA, *step);
            if (!samples)
                return fail(ExitUsage, samples.errorString());
            bytes = trajectoryCsv(doc->design, *stroke, samples.value());
        } else {
            auto overFlex = doubleOption(p, QStringLiteral("over-flex"));
            if (!overFlex)
                return ExitUsage;
            auto op = operatingPointAt(*doc, *stroke, !doc->thetaA0 && !p.isSet(kTheta0), *overFlex);
            if (!op)
                return fail(ExitInvalid, QStringLiteral("firmware: %1").arg(op.errorString()));
            bytes = firmwareHeader(*doc, *op);
        }
    }
    if (!p.isSet(kOut)) {
        printText(bytes);
        return ExitOk;
    }
    if (Status s = writeFileAtomically(p.value(kOut), bytes); !s)
        return fail(ExitInvalid, s.errorString());
    printJson({{QStringLiteral("written"), p.value(kOut)},
               {QStringLiteral("format"), format},
               {QStringLiteral("bytes"), bytes.size()}});
    return ExitOk;
}

} // namespace

std::vector<Command> designCommands()
{
    return {
        {QStringLiteral("simulate"), QStringLiteral("Sample a stroke: tip, exit point, pull, cos φ"), runSimulate},
        {QStringLiteral("sweep"), QStringLiteral("Evaluate every start-angle candidate (Fig. 5)"), runSweep},
        {QStringLiteral("optimize"), QStringLiteral("Best start angle and stroke, or one --theta0"), runOptimize},
        {QStringLiteral("optimize-design"), QStringLiteral("Optimise R_A, R_B, H, L within bounds for J, time, force or footprint"), runOptimizeDesign},
        {QStringLiteral("pareto"), QStringLiteral("Pareto front of stroke time against force margin"), runPareto},
        {QStringLiteral("compare"), QStringLiteral("Compare two designs (Fig. 7 / Table IV)"), runCompare},
        {QStringLiteral("export"), QStringLiteral("Write JSON, CSV, a firmware header, parts or models for other tools"), runExport},
    };
}

} // namespace dextra::cli
