// SPDX-License-Identifier: GPL-3.0-or-later
#include "design/parameterpanel.h"

#include "common/readouthost.h"
#include "design/designmodel.h"

#include "dextra/design/loadprediction.h"
#include "dextra/common/servounits.h"
#include "dextra/design/servolibrary.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFontMetrics>
#include <QFormLayout>
#include <QGroupBox>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPalette>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

#include <cmath>
#include <functional>
#include <optional>

namespace dextra {

namespace {

constexpr int kMergeWindowMs = 1000;
/// Width each line of the optimum label is elided to: below the Stroke box's 340 px minimum less
/// its margins, so no text ever asks the panel for more room.
constexpr int kOptimumLinePx = 300;

/**
 * A spin box that refuses a typed value outside its range instead of clamping it or dropping
 * the keys that leave it ("−5" would become 5, "99999999" 9999): the text stays while typing,
 * and Enter or leaving the field reports it through onOutOfRange and shows the value again.
 */
class BoundedSpinBox : public QDoubleSpinBox
{
public:
    using QDoubleSpinBox::QDoubleSpinBox;

    std::function<void(double typed)> onOutOfRange;

    QValidator::State validate(QString &text, int &pos) const override
    {
        const QValidator::State state = QDoubleSpinBox::validate(text, pos);
        if (state != QValidator::Invalid)
            return state;
        const QString bare = bareText(text);
        if (bare.isEmpty() || bare == QLatin1String("-") || bare == QLatin1String("+") || typedNumber(text))
            return QValidator::Intermediate;
        return state;
    }

    /// The number typed (in the shown unit), if the text is one.
    std::optional<double> typedNumber(const QString &text) const
    {
        const QString bare = bareText(text);
        bool ok = false;
        double v = locale().toDouble(bare, &ok);
        if (!ok)
            v = QLocale::c().toDouble(bare, &ok);
        return ok && std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
    }

protected:
    void keyPressEvent(QKeyEvent *event) override
    {
        if ((event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter) && refuseOutOfRange()) {
            event->accept();
            return;
        }
        QDoubleSpinBox::keyPressEvent(event);
    }
    void focusOutEvent(QFocusEvent *event) override
    {
        refuseOutOfRange();
        QDoubleSpinBox::focusOutEvent(event);
    }

private:
    QString bareText(QString text) const
    {
        if (!prefix().isEmpty() && text.startsWith(prefix()))
            text.remove(0, prefix().size());
        if (!suffix().isEmpty() && text.endsWith(suffix()))
            text.chop(suffix().size());
        else if (!suffix().trimmed().isEmpty() && text.trimmed().endsWith(suffix().trimmed()))
            text = text.trimmed().chopped(suffix().trimmed().size());
        text = text.trimmed();
        text.replace(QChar(0x2212), QLatin1Char('-')); // a typographic minus
        return text;
    }

    bool refuseOutOfRange()
    {
        const std::optional<double> typed = typedNumber(lineEdit()->text());
        if (!typed || (*typed >= minimum() && *typed <= maximum()))
            return false;
        lineEdit()->setText(prefix() + textFromValue(value()) + suffix());
        if (onOutOfRange)
            onOutOfRange(*typed);
        return true;
    }
};

QString fieldName(ParameterPanel::Field f)
{
    switch (f) {
    case ParameterPanel::RA: return ParameterPanel::tr("R_A");
    case ParameterPanel::RB: return ParameterPanel::tr("R_B");
    case ParameterPanel::H: return ParameterPanel::tr("H");
    case ParameterPanel::L: return ParameterPanel::tr("L");
    case ParameterPanel::StartAngle: return ParameterPanel::tr("θ_A0");
    case ParameterPanel::TargetPull: return ParameterPanel::tr("target pull ΔL");
    case ParameterPanel::Gamma: return ParameterPanel::tr("γ");
    case ParameterPanel::ThetaMin: return ParameterPanel::tr("θ_min");
    case ParameterPanel::ThetaMax: return ParameterPanel::tr("θ_max");
    case ParameterPanel::MaxStroke: return ParameterPanel::tr("max stroke");
    case ParameterPanel::MinClearance: return ParameterPanel::tr("min clearance");
    case ParameterPanel::Step: return ParameterPanel::tr("step δθ_A");
    case ParameterPanel::DoubleFieldCount: break;
    }
    return {};
}

/// The supply a model's figures are given at (the voltage to fall back on when switching model).
double ratedVoltageOf(const QString &model)
{
    // servoSpec() names the range when refused; any accepted voltage tells the rated one.
    for (double v : {12.0, 7.4, 6.0})
        if (const auto spec = servoSpec(model, v))
            return spec->ratedVoltage;
    return 12.0;
}

double &fieldRef(Design &d, ParameterPanel::Field f)
{
    switch (f) {
    case ParameterPanel::RA: return d.geometry.rA;
    case ParameterPanel::RB: return d.geometry.rB;
    case ParameterPanel::H: return d.geometry.h;
    case ParameterPanel::L: return d.geometry.l;
    case ParameterPanel::TargetPull: return d.targetPull;
    case ParameterPanel::Gamma: return d.gamma;
    case ParameterPanel::ThetaMin: return d.thetaMin;
    case ParameterPanel::ThetaMax: return d.thetaMax;
    case ParameterPanel::MaxStroke: return d.maxStroke;
    case ParameterPanel::MinClearance: return d.minClearance;
    case ParameterPanel::Step: return d.step;
    case ParameterPanel::StartAngle:
    case ParameterPanel::DoubleFieldCount: break;
    }
    Q_ASSERT(false);
    return d.gamma;
}

} // namespace

ParameterPanel::ParameterPanel(DesignModel *model, QWidget *parent)
    : QWidget(parent)
    , m_model(model)
    , m_candidates(new QSpinBox(this))
    , m_solver(new QComboBox(this))
    , m_optimalStart(new QCheckBox(tr("optimum"), this))
    , m_result(new QLabel(this))
    , m_refusal(new QLabel(this))
{
    static constexpr const char *kObjectNames[] = {"spinRA", "spinRB", "spinH", "spinL", "spinStartAngle",
                                                   "spinTargetPull", "spinGamma", "spinThetaMin", "spinThetaMax",
                                                   "spinMaxStroke", "spinMinClearance", "spinStep"};
    m_syncing = true; // configuring ranges and decimals below changes values: not edits
    for (int i = 0; i < DoubleFieldCount; ++i) {
        auto *spin = new BoundedSpinBox(this);
        spin->setObjectName(QString::fromLatin1(kObjectNames[i]));
        spin->setKeyboardTracking(false); // one edit per Enter / arrow step, not per keystroke
        spin->setAccelerated(true);
        m_spins[size_t(i)] = spin;
        const Field f = Field(i);
        connect(spin, &QDoubleSpinBox::valueChanged, this, [this, f](double v) { commitDouble(f, v); });
        spin->onOutOfRange = [this, f, spin](double typed) {
            const auto shown = [spin](double v) { return spin->textFromValue(v) + spin->suffix(); };
            m_refusal->setText(tr("%1: %2 refused, the value must be within %3 … %4; it stays %5.")
                                   .arg(fieldName(f), shown(typed), shown(spin->minimum()), shown(spin->maximum()),
                                        shown(spin->value())));
            m_refusal->show();
        };
    }
    for (Field f : {RA, RB, H, L, TargetPull, MinClearance}) {
        spinBox(f)->setSuffix(tr(" mm"));
        spinBox(f)->setDecimals(2);
        spinBox(f)->setSingleStep(0.5);
    }
    spinBox(RA)->setRange(0.1, DesignLimits::maxLength * 1e3);
    spinBox(RB)->setRange(0.1, DesignLimits::maxLength * 1e3);
    spinBox(H)->setRange(-DesignLimits::maxLength * 1e3, DesignLimits::maxLength * 1e3);
    spinBox(L)->setRange(-DesignLimits::maxLength * 1e3, DesignLimits::maxLength * 1e3);
    spinBox(TargetPull)->setRange(0.01, DesignLimits::maxLength * 1e3);
    spinBox(TargetPull)->setDecimals(3);
    spinBox(MinClearance)->setRange(0, 1000);
    spinBox(Gamma)->setRange(0, DesignLimits::maxGamma);
    spinBox(Gamma)->setDecimals(4);
    spinBox(Gamma)->setSingleStep(0.005);

    m_candidates->setObjectName(QStringLiteral("spinCandidates"));
    m_candidates->setRange(DesignLimits::minCandidates, 20000);
    m_candidates->setKeyboardTracking(false);
    m_solver->setObjectName(QStringLiteral("solverCombo"));
    m_solver->addItem(tr("exact (closed form)"), QVariant::fromValue(int(Solver::Exact)));
    m_solver->addItem(tr("paper (stepwise, Eq. 9)"), QVariant::fromValue(int(Solver::Paper)));
    m_optimalStart->setObjectName(QStringLiteral("optimalStartCheck"));
    m_optimalStart->setToolTip(tr("Follow the sweep's optimal start angle; untick (or drag the lever) to choose it"));

    auto *mech = new QGroupBox(tr("Mechanism"), this);
    auto *mechForm = new QFormLayout(mech);
    mechForm->addRow(tr("Lever R_A"), spinBox(RA));
    mechForm->addRow(tr("Pulley R_B"), spinBox(RB));
    mechForm->addRow(tr("Pulley height H"), spinBox(H));
    mechForm->addRow(tr("Pulley offset L"), spinBox(L));
    auto *startRow = new QHBoxLayout;
    startRow->addWidget(spinBox(StartAngle), 1);
    startRow->addWidget(m_optimalStart);
    mechForm->addRow(tr("Start angle θ_A0"), startRow);

    auto *opt = new QGroupBox(tr("Optimisation"), this);
    auto *optForm = new QFormLayout(opt);
    optForm->addRow(tr("Target pull ΔL"), spinBox(TargetPull));
    optForm->addRow(tr("Weight γ"), spinBox(Gamma));
    optForm->addRow(tr("Candidates k"), m_candidates);
    optForm->addRow(tr("Range θ_min"), spinBox(ThetaMin));
    optForm->addRow(tr("Range θ_max"), spinBox(ThetaMax));
    optForm->addRow(tr("Max stroke"), spinBox(MaxStroke));
    optForm->addRow(tr("Min clearance"), spinBox(MinClearance));
    optForm->addRow(tr("Solver"), m_solver);
    optForm->addRow(tr("Paper step δθ_A"), spinBox(Step));

    auto *res = new QGroupBox(tr("Stroke (from the core)"), this);
    auto *resLayout = new QVBoxLayout(res);
    m_result->setObjectName(QStringLiteral("resultLabel"));
    m_result->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_result->setWordWrap(true);
    m_result->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    res->setMinimumWidth(340);
    m_problem = new QLabel(res);
    m_problem->setObjectName(QStringLiteral("problemLabel"));
    m_problem->setWordWrap(true);
    m_problem->setTextFormat(Qt::PlainText);
    QPalette warn = m_problem->palette();
    warn.setColor(QPalette::WindowText, QColor(0xc0, 0x39, 0x2b));
    m_problem->setPalette(warn);
    m_problem->hide();
    m_result->setTextFormat(Qt::PlainText); // rich text would build a QTextDocument per change
    resLayout->addWidget(m_problem);
    resLayout->addWidget(new ReadoutHost(m_result, res)); // changes on every drag step: no relayout
    // The closed-form optimum under the numbers. Two lines whatever the case, each elided to a
    // fixed width: a drag that crosses from "applies" to "on a bound" must not lay the panel out.
    m_optimum = new QLabel(res);
    m_optimum->setObjectName(QStringLiteral("optimumLabel"));
    m_optimum->setTextFormat(Qt::PlainText);
    m_optimum->setWordWrap(false);
    m_optimum->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    resLayout->addWidget(new ReadoutHost(m_optimum, res));
    m_loadResult = new QLabel(res);
    m_loadResult->setObjectName(QStringLiteral("loadResultLabel"));
    m_loadResult->setTextFormat(Qt::PlainText);
    m_loadResult->setTextInteractionFlags(Qt::TextSelectableByMouse);
    resLayout->addWidget(new ReadoutHost(m_loadResult, res));
    m_resultBox = res;

    m_refusal->setObjectName(QStringLiteral("refusalLabel"));
    m_refusal->setWordWrap(true);
    m_refusal->setTextFormat(Qt::PlainText);
    m_refusal->setPalette(warn);
    m_refusal->hide();

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_refusal);
    layout->addWidget(mech);
    layout->addWidget(opt);
    layout->addWidget(buildLoadGroup());
    layout->addWidget(res);
    layout->addStretch();

    connect(m_candidates, &QSpinBox::valueChanged, this, [this](int k) {
        if (m_syncing)
            return;
        Design d = m_model->design();
        d.candidates = k;
        DesignState next = m_model->state();
        next.document.design = d;
        m_model->apply(next, tr("Change candidates"), int(DesignModel::EditParameter) + int(DoubleFieldCount), false);
    });
    connect(m_solver, &QComboBox::currentIndexChanged, this, [this](int index) {
        if (m_syncing || index < 0)
            return;
        DesignState next = m_model->state();
        next.document.design.solver = Solver(m_solver->itemData(index).toInt());
        m_model->apply(next, tr("Change solver"));
    });
    connect(m_optimalStart, &QCheckBox::toggled, this, [this](bool optimal) {
        if (m_syncing)
            return;
        DesignState next = m_model->state();
        if (optimal)
            next.document.thetaA0.reset();
        else
            next.document.thetaA0 = m_model->analysis().thetaA0;
        m_model->apply(next, optimal ? tr("Use the optimal start angle") : tr("Choose the start angle"));
    });
    m_syncing = false;
    // Every state change is followed by an analysis (at least the quick preview): sync once then.
    connect(m_model, &DesignModel::analysisChanged, this, &ParameterPanel::syncFromModel);
    setAngleUnit(AngleUnit::Degrees);
}

QString ParameterPanel::refusal() const
{
    return m_refusal->isHidden() ? QString() : m_refusal->text();
}

bool ParameterPanel::isAngle(Field f) const
{
    return f == StartAngle || f == ThetaMin || f == ThetaMax || f == MaxStroke || f == Step;
}

void ParameterPanel::setAngleUnit(AngleUnit unit)
{
    m_unit = unit;
    m_syncing = true;
    for (Field f : {StartAngle, ThetaMin, ThetaMax, MaxStroke, Step}) {
        QDoubleSpinBox *s = spinBox(f);
        s->setSuffix(units::angleSuffix(unit));
        s->setDecimals(f == Step ? units::angleDecimals(unit) + 1 : units::angleDecimals(unit));
        s->setRange(units::toAngle(f == Step ? DesignLimits::minStep : -4 * std::numbers::pi, unit),
                    units::toAngle(f == Step ? DesignLimits::maxStep : 4 * std::numbers::pi, unit));
        s->setSingleStep(unit == AngleUnit::Degrees ? (f == Step ? 0.05 : 0.5) : (f == Step ? 0.001 : 0.01));
    }
    m_syncing = false;
    syncFromModel();
}

void ParameterPanel::syncFromModel()
{
    m_syncing = true;
    Design d = m_model->design();
    const DesignAnalysis &a = m_model->analysis();
    for (int i = 0; i < DoubleFieldCount; ++i) {
        const Field f = Field(i);
        const double si = f == StartAngle ? a.thetaA0 : fieldRef(d, f);
        const double shown = isAngle(f) ? units::toAngle(si, m_unit)
                             : f == Gamma ? si
                                          : units::toMm(si);
        QDoubleSpinBox *spin = m_spins[size_t(i)];
        QSignalBlocker block(spin);
        // Compared as the box rounds it: setValue() repaints the box even when nothing changes.
        if (std::isfinite(shown) && spin->value() != QString::number(shown, 'f', spin->decimals()).toDouble())
            spin->setValue(shown);
    }
    {
        QSignalBlocker b1(m_candidates);
        if (m_candidates->value() != d.candidates)
            m_candidates->setValue(d.candidates);
        QSignalBlocker b2(m_solver);
        m_solver->setCurrentIndex(m_solver->findData(int(d.solver)));
        QSignalBlocker b3(m_optimalStart);
        m_optimalStart->setChecked(!m_model->state().document.thetaA0.has_value());
    }
    spinBox(Step)->setEnabled(d.solver == Solver::Paper);

    const Stroke &s = a.stroke;
    const QString problem = a.problem(m_unit);
    if (m_problem->text() != problem)
        m_problem->setText(problem);
    m_problem->setVisible(!problem.isEmpty());
    QString text;
    if (a.valid) {
        // An infeasible stroke has no Δθ_A, J or end: "—", never a 0 that reads like a result.
        const QString none = QStringLiteral("—");
        const auto ifFeasible = [&](const QString &value) { return s.feasible ? value : none; };
        text += tr("θ_A0 %1 · Δθ_A %2\ncos φ0 %3 · cos φ end %4 · min %5\nJ %6 · pulled %7\n"
                   "min clearance %8 · stroke time %9")
                    .arg(units::angle(a.thetaA0, m_unit), ifFeasible(units::angle(s.deltaThetaA, m_unit)),
                         a.startPose.valid ? units::number(a.startPose.cosPhi, 4) : none,
                         ifFeasible(units::number(s.cosPhiEnd, 4)), ifFeasible(units::number(s.cosPhiMin, 4)),
                         ifFeasible(units::number(s.costJ, 5)), ifFeasible(units::mm(s.pullLength, 2)),
                         units::mm(s.minClearance, 2), ifFeasible(units::milliseconds(a.load.strokeTime)));
        if (d.solver == Solver::Paper && !m_model->analysisPending() && a.sweep.feasible()
            && a.sweep.bestIndex < int(a.sweep.candidates.size())) {
            const double err = a.sweep.candidates[size_t(a.sweep.bestIndex)].paperDeltaThetaAError;
            text += QLatin1Char('\n') + tr("paper method − exact: Δθ_A %1").arg(units::angle(err, m_unit, 4));
        }
        if (m_model->analysisPending())
            text += QLatin1Char('\n') + tr("full sweep running… (showing a quick exact preview)");
    }
    if (m_result->text() != text)
        m_result->setText(text);
    updateOptimumLine();
    syncLoadFromModel();
    m_syncing = false;
}

void ParameterPanel::updateOptimumLine()
{
    const DesignAnalysis &a = m_model->analysis();
    const QString full = describeAnalyticOptimum(a.valid ? a.sweep.analytic : AnalyticOptimum{}, a.design, m_unit);
    const QFontMetrics fm = m_optimum->fontMetrics();
    QStringList lines = full.split(QLatin1Char('\n'));
    for (QString &line : lines)
        line = fm.elidedText(line, Qt::ElideRight, kOptimumLinePx);
    const QString shown = lines.join(QLatin1Char('\n'));
    if (m_optimum->text() != shown)
        m_optimum->setText(shown);
    // The whole sentence and the core's own reason, for when a line is cut short.
    const QString tip = a.valid && !a.sweep.analytic.applies && !a.sweep.analytic.reason.isEmpty()
                            ? full + QLatin1Char('\n') + a.sweep.analytic.reason
                            : full;
    if (m_optimum->toolTip() != tip)
        m_optimum->setToolTip(tip);
}

QWidget *ParameterPanel::buildLoadGroup()
{
    auto *group = new QGroupBox(tr("Servo and finger load"), this);
    auto *form = new QFormLayout(group);
    m_servoModel = new QComboBox(group);
    m_servoModel->setObjectName(QStringLiteral("servoCombo"));
    for (const QString &model : servoModels())
        m_servoModel->addItem(model == QLatin1String("custom") ? tr("custom") : model, model);
    m_voltage = new QDoubleSpinBox(group);
    m_voltage->setObjectName(QStringLiteral("spinVoltage"));
    m_voltage->setSuffix(tr(" V"));
    m_voltage->setDecimals(1);
    m_voltage->setSingleStep(0.1);
    m_voltage->setKeyboardTracking(false);
    m_fingerSet = new QComboBox(group);
    m_fingerSet->setObjectName(QStringLiteral("fingerSetCombo"));
    m_fingerSet->addItem(tr("one finger (the paper's measurement)"), 0);
    m_fingerSet->addItem(tr("motor 1: index + middle"), 1);
    m_fingerSet->addItem(tr("motor 2: ring + little + thumb"), 2);
    m_fingerSet->setToolTip(tr("The fingers this motor pulls against: their return-tendon preload, stiffness and mass"));
    m_friction = new QDoubleSpinBox(group);
    m_friction->setObjectName(QStringLiteral("spinFriction"));
    m_friction->setRange(0, FingerLoadLimits::maxFriction);
    m_friction->setDecimals(3);
    m_friction->setSingleStep(0.01);
    m_friction->setKeyboardTracking(false);
    m_friction->setToolTip(tr("Capstan friction μ of the tendon over the pulley: the motor pulls e^(μ·wrap) times the fingers' tension"));
    form->addRow(tr("Servo"), m_servoModel);
    form->addRow(tr("Supply"), m_voltage);
    form->addRow(tr("Fingers"), m_fingerSet);
    form->addRow(tr("Friction μ"), m_friction);

    connect(m_servoModel, &QComboBox::currentIndexChanged, this, [this](int index) {
        if (m_syncing || index < 0)
            return;
        Design d = m_model->design();
        d.servoModel = m_servoModel->itemData(index).toString();
        // Another model's range may not hold the current supply: take its rated voltage then.
        if (!servoSpec(d.servoModel, d.supplyVoltage))
            d.supplyVoltage = ratedVoltageOf(d.servoModel);
        applyLoadEdit(d, tr("Change servo"));
    });
    connect(m_voltage, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        if (m_syncing)
            return;
        Design d = m_model->design();
        d.supplyVoltage = v;
        applyLoadEdit(d, tr("Change supply voltage"));
    });
    connect(m_fingerSet, &QComboBox::currentIndexChanged, this, [this](int index) {
        const int preset = m_fingerSet->itemData(index).toInt();
        if (m_syncing || index < 0 || preset < 0)
            return;
        Design d = m_model->design();
        const double friction = d.load.friction;
        d.load = preset == 0 ? FingerLoad::singleFinger() : FingerLoad::builtHandMotor(preset - 1);
        d.load.friction = friction;
        applyLoadEdit(d, tr("Change finger load"));
    });
    connect(m_friction, &QDoubleSpinBox::valueChanged, this, [this](double mu) {
        if (m_syncing)
            return;
        Design d = m_model->design();
        d.load.friction = mu;
        applyLoadEdit(d, tr("Change friction"));
    });
    return group;
}

void ParameterPanel::applyLoadEdit(const Design &d, const QString &text)
{
    DesignState next = m_model->state();
    next.document.design = d;
    m_model->apply(next, text);
}

void ParameterPanel::syncLoadFromModel()
{
    const Design &d = m_model->design();
    {
        QSignalBlocker b1(m_servoModel);
        m_servoModel->setCurrentIndex(m_servoModel->findData(d.servoModel));
        QSignalBlocker b2(m_voltage);
        const double rated = ratedVoltageOf(d.servoModel);
        if (const auto spec = servoSpec(d.servoModel, rated)) {
            if (m_voltage->minimum() != spec->minVoltage || m_voltage->maximum() != spec->maxVoltage)
                m_voltage->setRange(spec->minVoltage, spec->maxVoltage);
        }
        if (m_voltage->value() != d.supplyVoltage)
            m_voltage->setValue(d.supplyVoltage);
        QSignalBlocker b3(m_fingerSet);
        int preset = -1;
        for (int i = 0; i < 3; ++i) {
            FingerLoad candidate = i == 0 ? FingerLoad::singleFinger() : FingerLoad::builtHandMotor(i - 1);
            candidate.friction = d.load.friction;
            if (candidate == d.load)
                preset = i;
        }
        // A finger set from a file that matches no preset is shown as such, not as a preset.
        const int fromFile = m_fingerSet->findData(-1);
        if (preset < 0 && fromFile < 0)
            m_fingerSet->addItem(tr("from the design file (%n finger(s))", nullptr, int(d.load.fingers.size())), -1);
        else if (preset >= 0 && fromFile >= 0)
            m_fingerSet->removeItem(fromFile);
        m_fingerSet->setCurrentIndex(m_fingerSet->findData(preset));
        QSignalBlocker b4(m_friction);
        if (m_friction->value() != d.load.friction)
            m_friction->setValue(d.load.friction);
    }
    const QString text = loadResultText();
    if (m_loadResult->text() != text)
        m_loadResult->setText(text);
    m_loadResult->setToolTip(m_model->analysis().load.reason);
}

QString ParameterPanel::loadResultText() const
{
    // Always two lines, whatever the numbers: the box must not lay out again while dragging.
    const DesignAnalysis &a = m_model->analysis();
    const LoadPrediction &p = a.load;
    const QString none = QStringLiteral("—");
    if (!a.valid || !a.stroke.feasible)
        return tr("load: stroke %1 · flexion %2\nforce margin %3 · %4").arg(none, none, none, none);
    QString verdict;
    if (p.closes)
        verdict = tr("closes");
    else if (p.stallDeltaThetaA >= 0)
        verdict = tr("does not close: stalls at Δθ_A %1").arg(units::angle(p.stallDeltaThetaA, m_unit));
    else
        verdict = tr("does not close: margin below 1");
    return tr("load: stroke %1 · flexion %2\nforce margin %3 · %4")
        .arg(units::milliseconds(p.strokeTime), units::milliseconds(p.flexionTime), units::number(p.forceMarginMin, 2), verdict);
}

void ParameterPanel::commitDouble(Field f, double shown)
{
    if (m_syncing)
        return;
    DesignState next = m_model->state();
    const double si = isAngle(f) ? units::fromAngle(shown, m_unit) : f == Gamma ? shown : units::fromMm(shown);
    if (f == StartAngle)
        next.document.thetaA0 = si;
    else
        fieldRef(next.document.design, f) = si;
    m_refusal->hide();
    const bool merge = m_lastField == f && m_lastEdit.isValid() && m_lastEdit.elapsed() < kMergeWindowMs;
    m_lastField = f;
    m_lastEdit.restart();
    m_model->apply(next, tr("Change %1").arg(fieldName(f)), int(DesignModel::EditParameter) + int(f), merge);
}

} // namespace dextra
