// SPDX-License-Identifier: GPL-3.0-or-later
#include "control/calibrationwizard.h"
#include "control/overflexbox.h"
#include "control/wrappedlabel.h"

#include "dextra/bus/busworker.h"
#include "dextra/bus/handconnection.h"
#include "dextra/bus/calibration.h"
#include "dextra/design/operatingpoint.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMetaObject>
#include <QPushButton>
#include <QShortcut>
#include <QVBoxLayout>
#include <QWizardPage>

#include <cmath>
#include <numbers>

namespace dextra {

namespace {

constexpr double kDeg = 180 / std::numbers::pi;
constexpr int kJogSteps[] = {-100, -10, -1, 1, 10, 100};
const QString kErrorStyle = QStringLiteral("color: #c62828;");

/// `widget` named for tests and style sheets.
template<class W>
W *named(W *widget, const QString &objectName)
{
    widget->setObjectName(objectName);
    return widget;
}

QString orDash(int step)
{
    return step >= 0 ? QString::number(step) : QStringLiteral("—");
}

} // namespace

/// What every page starts with: its title, what to do on it, and the wizard it works for.
class CalibrationWizardPage : public QWizardPage
{
protected:
    CalibrationWizardPage(CalibrationWizard *w, const QString &title, const QString &instructions)
        : m_w(w)
    {
        setTitle(title);
        setSubTitle(instructions);
    }

    CalibrationWizard *m_w;
};

// ---- page 1: IDs ---------------------------------------------------------------------------

class IdsWizardPage : public CalibrationWizardPage
{
public:
    explicit IdsWizardPage(CalibrationWizard *w)
        : CalibrationWizardPage(w, CalibrationWizard::tr("1. Servo IDs, one servo at a time"),
                                CalibrationWizard::tr("Connect only one servo to the bus (unplug the other), then Scan. Give the "
                                          "servo found the ID of the motor it drives. Then connect the other servo "
                                          "alone and repeat. Two servos with the same ID answer on top of each other, "
                                          "so an ID that already answers is refused."))
    {
        m_scan = named(new QPushButton(CalibrationWizard::tr("Scan")), QStringLiteral("scanIds"));
        m_found = named(wrappedLabel({}), QStringLiteral("foundServos"));
        m_servo = named(new QComboBox, QStringLiteral("foundServo"));
        m_skip = named(new QCheckBox(CalibrationWizard::tr("The IDs are right already: skip this step")), QStringLiteral("skipIds"));
        auto *grid = new QGridLayout;
        grid->addWidget(m_scan, 0, 0);
        grid->addWidget(m_found, 0, 1, 1, 2);
        grid->addWidget(new QLabel(CalibrationWizard::tr("Servo found")), 1, 0);
        grid->addWidget(m_servo, 1, 1, 1, 2);
        for (int m = 0; m < 2; ++m) {
            m_assign[m] = named(new QPushButton(CalibrationWizard::tr("Make it motor %1 (ID %2)").arg(m + 1).arg(w->motorId(m))), QStringLiteral("assignMotor%1").arg(m + 1));
            m_state[m] = named(new QLabel, QStringLiteral("idState%1").arg(m + 1));
            grid->addWidget(m_assign[m], 2 + m, 1);
            grid->addWidget(m_state[m], 2 + m, 2);
            QObject::connect(m_assign[m], &QPushButton::clicked, this, [this, m] {
                if (m_servo->currentIndex() >= 0)
                    m_w->changeId(m_servo->currentData().toInt(), m_w->motorId(m));
            });
        }
        grid->setColumnStretch(2, 1);
        QObject::connect(m_scan, &QPushButton::clicked, this, [this] { m_w->scan(); });
        QObject::connect(m_skip, &QCheckBox::toggled, this, [this] { Q_EMIT completeChanged(); });
        auto *layout = new QVBoxLayout(this);
        layout->addLayout(grid);
        layout->addWidget(m_skip);
        layout->addStretch();
    }

    static QString nameOf(const ServoInfo &s)
    {
        return CalibrationWizard::tr("ID %1 (model %2, firmware %3.%4)")
            .arg(s.id).arg(s.model).arg(s.firmwareMajor).arg(s.firmwareMinor);
    }

    /// After a scan: the servos found, the selection kept where it still answers.
    void refreshFound()
    {
        const int selected = m_servo->currentData().toInt();
        m_servo->clear();
        for (const ServoInfo &s : m_w->m_found)
            m_servo->addItem(nameOf(s), s.id);
        if (const int i = m_servo->findData(selected); i >= 0)
            m_servo->setCurrentIndex(i);
    }

    bool isComplete() const override
    {
        return m_w->linkUp() && (m_skip->isChecked() || (m_w->m_idConfirmed[0] && m_w->m_idConfirmed[1]));
    }

    void refresh()
    {
        const bool up = m_w->linkUp();
        const bool idle = up && !m_w->m_scanning;
        m_scan->setEnabled(idle);
        m_servo->setEnabled(idle);
        m_skip->setEnabled(up);
        QStringList names;
        for (const ServoInfo &s : m_w->m_found)
            names << nameOf(s);
        if (m_w->m_scanning)
            m_found->setText(CalibrationWizard::tr("Scanning IDs 0–253…"));
        else if (!m_w->m_scanned)
            m_found->setText(CalibrationWizard::tr("Not scanned yet."));
        else if (names.isEmpty())
            m_found->setText(CalibrationWizard::tr("No servo answered. Check power, wiring and baud rate."));
        else
            m_found->setText(CalibrationWizard::tr("Found: %1").arg(names.join(QStringLiteral("; "))));
        if (names.size() > 1)
            m_found->setText(m_found->text() + QLatin1Char('\n')
                             + CalibrationWizard::tr("More than one servo answers: for an ID change, leave only one on the bus."));
        for (int m = 0; m < 2; ++m) {
            m_assign[m]->setEnabled(idle && m_servo->count() > 0);
            m_state[m]->setText(m_w->m_idConfirmed[m] ? CalibrationWizard::tr("✓ ID %1 answers").arg(m_w->motorId(m))
                                                      : CalibrationWizard::tr("ID %1 not seen yet").arg(m_w->motorId(m)));
        }
        Q_EMIT completeChanged();
    }

private:
    QPushButton *m_scan;
    QLabel *m_found;
    QComboBox *m_servo;
    QPushButton *m_assign[2];
    QLabel *m_state[2];
    QCheckBox *m_skip;
};

// ---- page 2: midpoint ----------------------------------------------------------------------

class MidpointWizardPage : public CalibrationWizardPage
{
public:
    explicit MidpointWizardPage(CalibrationWizard *w)
        : CalibrationWizardPage(w, CalibrationWizard::tr("2. Mid-point calibration"),
                                CalibrationWizard::tr("Per servo: switch its torque off, move the lever by hand to the middle of its "
                                          "travel (finger half flexed) and hold it still, then Set mid-point: that position "
                                          "becomes step 2048, so the travel stays clear of the encoder's 0/4095 wrap."))
    {
        auto *grid = new QGridLayout;
        for (int m = 0; m < 2; ++m) {
            m_position[m] = named(new QLabel, QStringLiteral("midpointPosition%1").arg(m + 1));
            m_torqueOff[m] = named(new QPushButton(CalibrationWizard::tr("Torque off")), QStringLiteral("torqueOff%1").arg(m + 1));
            m_torqueOff[m]->setToolTip(CalibrationWizard::tr("Switches this servo's torque off (or on again); the label says what a click does"));
            m_midpoint[m] = named(new QPushButton(CalibrationWizard::tr("Lever at mid: set mid-point")), QStringLiteral("midpoint%1").arg(m + 1));
            m_state[m] = new QLabel;
            grid->addWidget(new QLabel(CalibrationWizard::tr("Motor %1 (ID %2)").arg(m + 1).arg(w->motorId(m))), m, 0);
            grid->addWidget(m_position[m], m, 1);
            grid->addWidget(m_torqueOff[m], m, 2);
            grid->addWidget(m_midpoint[m], m, 3);
            grid->addWidget(m_state[m], m, 4);
            QObject::connect(m_torqueOff[m], &QPushButton::clicked, this, [this, m] {
                if (m_w->m_torqueOn[m] == false)
                    m_w->setTorque(m, true);
                else
                    m_w->torqueOff(m);
            });
            QObject::connect(m_midpoint[m], &QPushButton::clicked, this, [this, m] { m_w->calibrateMidpoint(m); });
        }
        grid->setColumnStretch(4, 1);
        m_skip = named(new QCheckBox(CalibrationWizard::tr("The servos are centred already: skip this step")), QStringLiteral("skipMidpoint"));
        QObject::connect(m_skip, &QCheckBox::toggled, this, [this] { Q_EMIT completeChanged(); });
        auto *layout = new QVBoxLayout(this);
        layout->addLayout(grid);
        layout->addWidget(m_skip);
        layout->addStretch();
    }

    bool isComplete() const override
    {
        return m_w->linkUp() && (m_skip->isChecked() || (m_w->m_midpointDone[0] && m_w->m_midpointDone[1]));
    }

    void refresh()
    {
        const bool up = m_w->linkUp();
        m_skip->setEnabled(up);
        for (int m = 0; m < 2; ++m) {
            const std::optional<bool> torque = m_w->m_torqueOn[m];
            const QString state = !torque ? QString() : *torque ? CalibrationWizard::tr(" · torque on") : CalibrationWizard::tr(" · torque off");
            m_position[m]->setText(CalibrationWizard::tr("position %1").arg(orDash(m_w->m_present[m])) + state);
            // The button offers the opposite of the present state (unknown counts as on).
            m_torqueOff[m]->setText(torque == false ? CalibrationWizard::tr("Torque on") : CalibrationWizard::tr("Torque off"));
            m_torqueOff[m]->setEnabled(up);
            m_midpoint[m]->setEnabled(up && torque == false);
            m_state[m]->setText(m_w->m_midpointDone[m] ? CalibrationWizard::tr("✓ centred") : QString());
        }
        Q_EMIT completeChanged();
    }

private:
    QLabel *m_position[2];
    QPushButton *m_torqueOff[2];
    QPushButton *m_midpoint[2];
    QLabel *m_state[2];
    QCheckBox *m_skip;
};

// ---- pages 3 and 4: record one motor -------------------------------------------------------

class RecordWizardPage : public CalibrationWizardPage
{
public:
    RecordWizardPage(CalibrationWizard *w, int motor)
        : CalibrationWizardPage(
              w, CalibrationWizard::tr("3. Motor %1 (ID %2): extension and flexion").arg(motor + 1).arg(w->motorId(motor)),
              CalibrationWizard::tr("Switch torque on and jog until the finger is fully extended, Record extension; "
                                    "jog until it lies on the palm, Record flexion. With torque off you can move "
                                    "the lever by hand instead. Goals outside the present soft limits are refused; "
                                    "Next switches this motor's torque off."))
        , m_motor(motor)
    {
        setObjectName(QStringLiteral("recordPage%1").arg(motor + 1));
        m_present = named(new QLabel, QStringLiteral("present"));
        QFont big = m_present->font();
        big.setPointSizeF(big.pointSizeF() * 1.6);
        big.setBold(true);
        m_present->setFont(big);
        m_torque = named(new QCheckBox(CalibrationWizard::tr("Torque on")), QStringLiteral("torque"));
        QObject::connect(m_torque, &QCheckBox::clicked, this, [this](bool on) { m_w->setTorque(m_motor, on); });
        auto *jog = new QHBoxLayout;
        jog->addWidget(new QLabel(CalibrationWizard::tr("Jog")));
        for (int delta : kJogSteps) {
            auto *b = new QPushButton(delta > 0 ? QStringLiteral("+%1").arg(delta) : QStringLiteral("−%1").arg(-delta));
            b->setObjectName(QStringLiteral("jog%1%2").arg(delta > 0 ? QStringLiteral("+") : QString()).arg(delta));
            QObject::connect(b, &QPushButton::clicked, this, [this, delta] { m_w->jog(m_motor, delta); });
            jog->addWidget(b);
            m_jog << b;
        }
        jog->addStretch();
        m_recordExtension = named(new QPushButton(CalibrationWizard::tr("Record extension")), QStringLiteral("recordExtension"));
        m_recordFlexion = named(new QPushButton(CalibrationWizard::tr("Record flexion")), QStringLiteral("recordFlexion"));
        QObject::connect(m_recordExtension, &QPushButton::clicked, this, [this] { m_w->record(m_motor, false); });
        QObject::connect(m_recordFlexion, &QPushButton::clicked, this, [this] { m_w->record(m_motor, true); });
        m_recorded = named(new QLabel, QStringLiteral("recorded"));
        m_limits = wrappedLabel({});
        m_travelWarning = named(wrappedLabel({}), QStringLiteral("travelWarning"));
        m_travelWarning->setStyleSheet(kErrorStyle);
        auto *records = new QHBoxLayout;
        records->addWidget(m_recordExtension);
        records->addWidget(m_recordFlexion);
        records->addWidget(m_recorded, 1);
        auto *top = new QHBoxLayout;
        top->addWidget(m_present, 1);
        top->addWidget(m_torque);
        auto *layout = new QVBoxLayout(this);
        layout->addLayout(top);
        layout->addLayout(jog);
        layout->addLayout(records);
        layout->addWidget(m_limits);
        layout->addWidget(m_travelWarning);
        layout->addStretch();
    }

    bool isComplete() const override
    {
        return m_w->linkUp() && m_w->m_extension[m_motor] >= 0 && m_w->m_flexion[m_motor] >= 0;
    }

    /// Leaving the page switches the motor's torque off: a motor left pressing the finger
    /// onto the palm stalls at full load and heats up while the later pages are read.
    bool validatePage() override
    {
        if (m_torque->isChecked())
            m_w->setTorque(m_motor, false);
        return true;
    }

    void setTorqueShown(bool on)
    {
        m_torque->setChecked(on);
        refresh();
    }

    void refresh()
    {
        const bool up = m_w->linkUp();
        const int present = m_w->m_present[m_motor];
        m_present->setText(CalibrationWizard::tr("Position %1").arg(orDash(present)));
        m_torque->setEnabled(up);
        // Jogs move nothing with torque off: enabled only once torque on was asked for.
        for (QPushButton *b : m_jog) {
            b->setEnabled(up && present >= 0 && m_torque->isChecked());
            b->setToolTip(m_torque->isChecked() ? QString() : CalibrationWizard::tr("Switch torque on to jog"));
        }
        m_recordExtension->setEnabled(up && present >= 0);
        m_recordFlexion->setEnabled(up && present >= 0);
        m_recorded->setText(CalibrationWizard::tr("extension %1 · flexion %2")
                                .arg(orDash(m_w->m_extension[m_motor]), orDash(m_w->m_flexion[m_motor])));
        const MotorCalibration &c = m_w->m_calibrations[m_motor];
        const bool outside = present >= 0 && !c.withinLimits(present);
        m_limits->setStyleSheet(outside ? kErrorStyle : QString());
        m_limits->setText(outside ? CalibrationWizard::tr("Position %1 is outside the present soft limits %2…%3 (the old "
                                                          "calibration): jogs there are refused. Move the lever by hand "
                                                          "with torque off and record.")
                                        .arg(present).arg(c.minStep).arg(c.maxStep)
                                  : CalibrationWizard::tr("Present soft limits (until the new calibration is saved): %1…%2")
                                        .arg(c.minStep).arg(c.maxStep));
        const QString warning = m_w->designFitWarning(m_motor);
        m_travelWarning->setText(warning);
        m_travelWarning->setVisible(!warning.isEmpty());
        Q_EMIT completeChanged();
    }

private:
    int m_motor;
    QLabel *m_present;
    QCheckBox *m_torque;
    QList<QPushButton *> m_jog;
    QPushButton *m_recordExtension;
    QPushButton *m_recordFlexion;
    QLabel *m_recorded;
    QLabel *m_limits;
    QLabel *m_travelWarning;
};

// ---- page 5: direction, reference pose, limits ---------------------------------------------

class ResultWizardPage : public CalibrationWizardPage
{
public:
    explicit ResultWizardPage(CalibrationWizard *w)
        : CalibrationWizardPage(w, CalibrationWizard::tr("4. Direction and reference pose"),
                                CalibrationWizard::tr("θ_A grows during flexion, so the direction is the sign of flexion − extension. "
                                          "Give the lever angle θ_A at the recorded extension (default: the design's θ_A0). "
                                          "The soft limits are the recorded travel plus a 20-step margin."))
    {
        auto *row = new QHBoxLayout;
        for (int m = 0; m < 2; ++m) {
            auto *box = new QGroupBox(CalibrationWizard::tr("Motor %1 (ID %2)").arg(m + 1).arg(w->motorId(m)));
            auto *g = new QGridLayout(box);
            m_reference[m] = named(new QDoubleSpinBox, QStringLiteral("reference%1").arg(m + 1));
            m_reference[m]->setRange(0, 360);
            m_reference[m]->setDecimals(2);
            m_reference[m]->setSuffix(QStringLiteral("°"));
            m_reference[m]->setValue((w->m_haveStroke ? w->m_stroke.thetaA0 : w->m_calibrations[m].thetaRef) * kDeg);
            QObject::connect(m_reference[m], &QDoubleSpinBox::valueChanged, this, [this] { refresh(); });
            m_result[m] = wrappedLabel({});
            m_result[m]->setObjectName(QStringLiteral("result%1").arg(m + 1));
            m_result[m]->setTextInteractionFlags(Qt::TextSelectableByMouse);
            g->addWidget(new QLabel(CalibrationWizard::tr("θ_A at extension")), 0, 0);
            g->addWidget(m_reference[m], 0, 1);
            g->addWidget(m_result[m], 1, 0, 1, 2);
            g->setRowStretch(2, 1);
            row->addWidget(box);
        }
        auto *layout = new QVBoxLayout(this);
        layout->addLayout(row, 1);
    }

    double referenceTheta(int motor) const { return m_reference[motor]->value() / kDeg; }

    bool isComplete() const override { return m_w->result(0) && m_w->result(1); }

    void refresh()
    {
        for (int m = 0; m < 2; ++m) {
            const auto c = m_w->result(m);
            if (!c) {
                m_result[m]->setStyleSheet(kErrorStyle);
                m_result[m]->setText(CalibrationWizard::tr("Refused: %1").arg(m_w->resultError(m)));
                continue;
            }
            m_result[m]->setStyleSheet(QString());
            m_result[m]->setText(
                CalibrationWizard::tr("Recorded: extension %1, flexion %2\n"
                                      "Direction: %3 (steps %4 during flexion)\n"
                                      "Soft limits: %5…%6\n"
                                      "θ_A = %7° %8 (step − %9) · 360°/4096\n"
                                      "θ_A at flexion: %10°, travel %11°")
                    .arg(m_w->m_extension[m]).arg(m_w->m_flexion[m])
                    .arg(c->direction > 0 ? QStringLiteral("+1") : QStringLiteral("−1"))
                    .arg(c->direction > 0 ? CalibrationWizard::tr("grow") : CalibrationWizard::tr("fall"))
                    .arg(c->minStep).arg(c->maxStep)
                    .arg(c->thetaRef * kDeg, 0, 'f', 2)
                    .arg(c->direction > 0 ? QStringLiteral("+") : QStringLiteral("−"))
                    .arg(c->stepRef)
                    .arg(c->stepToTheta(m_w->m_flexion[m]) * kDeg, 0, 'f', 2)
                    .arg((c->stepToTheta(m_w->m_flexion[m]) - c->thetaRef) * kDeg, 0, 'f', 2));
        }
        Q_EMIT completeChanged();
    }

private:
    QDoubleSpinBox *m_reference[2];
    QLabel *m_result[2];
};

// ---- page 6: save and apply the design -----------------------------------------------------

class FinishWizardPage : public CalibrationWizardPage
{
public:
    explicit FinishWizardPage(CalibrationWizard *w)
        : CalibrationWizardPage(w, CalibrationWizard::tr("5. Save and apply the design"),
                                CalibrationWizard::tr("Save writes both calibrations into the design file's motors section (one step "
                                          "Edit ▸ Undo reverts) and makes their soft limits active. Then, optionally, drive "
                                          "to the design's θ_A0 and flex to θ_A0 + Δθ_A + over-flex. Finish saves too."))
    {
        m_save = named(new QPushButton(CalibrationWizard::tr("Save into the design")), QStringLiteral("saveCalibration"));
        m_saved = named(wrappedLabel({}), QStringLiteral("savedState"));
        m_overFlex = named(overFlexBox(), QStringLiteral("overFlex"));
        // The record pages warn when the recorded travel cannot take the stroke plus this.
        QObject::connect(m_overFlex, &QDoubleSpinBox::valueChanged, this, [this] { m_w->refreshPages(); });
        m_extension = named(new QPushButton(CalibrationWizard::tr("Drive to θ_A0")), QStringLiteral("driveExtension"));
        m_flexion = named(new QPushButton(CalibrationWizard::tr("Flex to θ_A0 + Δθ_A + over-flex")), QStringLiteral("driveFlexion"));
        m_design = wrappedLabel({});
        QObject::connect(m_save, &QPushButton::clicked, this, [this] { m_w->save(); });
        QObject::connect(m_extension, &QPushButton::clicked, this, [this] { m_w->driveDesign(false, overFlex()); });
        QObject::connect(m_flexion, &QPushButton::clicked, this, [this] { m_w->driveDesign(true, overFlex()); });
        auto *saveRow = new QHBoxLayout;
        saveRow->addWidget(m_save);
        saveRow->addWidget(m_saved, 1);
        auto *applyRow = new QHBoxLayout;
        applyRow->addWidget(new QLabel(CalibrationWizard::tr("Over-flex")));
        applyRow->addWidget(m_overFlex);
        applyRow->addWidget(m_extension);
        applyRow->addWidget(m_flexion);
        applyRow->addStretch();
        auto *apply = new QGroupBox(CalibrationWizard::tr("Apply design (optional)"));
        auto *applyLayout = new QVBoxLayout(apply);
        applyLayout->addWidget(m_design);
        applyLayout->addLayout(applyRow);
        auto *layout = new QVBoxLayout(this);
        layout->addLayout(saveRow);
        layout->addWidget(apply);
        layout->addStretch();
    }

    void initializePage() override { refresh(); }

    double overFlex() const { return overFlexRadians(m_overFlex); }

    bool validatePage() override
    {
        if (!upToDate())
            m_w->save();
        return upToDate();
    }

    bool upToDate() const
    {
        const auto a = m_w->result(0), b = m_w->result(1);
        return a && b && m_w->m_saved == QList<MotorCalibration>{*a, *b};
    }

    void setDrivenExtension(bool on) { m_drivenExtension = on; }

    void refresh()
    {
        const bool saved = upToDate();
        m_saved->setText(saved ? CalibrationWizard::tr("✓ Saved into the design; the new soft limits are active.")
                               : CalibrationWizard::tr("Not saved yet."));
        const bool canApply = saved && m_w->linkUp() && m_w->m_haveStroke;
        m_extension->setEnabled(canApply);
        m_flexion->setEnabled(canApply && m_drivenExtension);
        m_overFlex->setEnabled(m_w->m_haveStroke);
        m_design->setText(m_w->m_haveStroke
                              ? CalibrationWizard::tr("The design: θ_A0 = %1°, Δθ_A = %2°.")
                                    .arg(m_w->m_stroke.thetaA0 * kDeg, 0, 'f', 2)
                                    .arg(m_w->m_stroke.deltaThetaA * kDeg, 0, 'f', 2)
                              : CalibrationWizard::tr("The design has no feasible stroke to apply."));
    }

private:
    QPushButton *m_save;
    QLabel *m_saved;
    QDoubleSpinBox *m_overFlex;
    QPushButton *m_extension;
    QPushButton *m_flexion;
    QLabel *m_design;
    bool m_drivenExtension = false;
};

// ---- the wizard ----------------------------------------------------------------------------

CalibrationWizard::CalibrationWizard(HandConnection *hand, const QList<MotorCalibration> &calibrations,
                                     const Stroke &designStroke, bool linkUp, const QList<int> &servoIds, QWidget *parent)
    : QWizard(parent)
    , m_hand(hand)
    , m_bus(hand ? hand->worker() : nullptr)
    , m_stroke(designStroke)
    , m_haveStroke(designStroke.feasible)
    , m_linkUp(linkUp)
    , m_link(wrappedLabel({}))
    , m_message(wrappedLabel({}))
    , m_stop(new QPushButton(tr("EMERGENCY STOP (Esc)")))
{
    setObjectName(QStringLiteral("calibrationWizard"));
    setWindowTitle(tr("Calibration wizard"));
    for (int m = 0; m < 2; ++m) {
        m_calibrations << (m < calibrations.size() ? calibrations[m] : MotorCalibration::defaultFor(m));
        m_motorIds[m] = m_calibrations[m].id;
        m_idConfirmed[m] = linkUp && servoIds.contains(m_motorIds[m]);
    }
    setOption(QWizard::NoBackButtonOnStartPage);
    setOption(QWizard::NoCancelButtonOnLastPage);

    m_idsPage = new IdsWizardPage(this);
    m_midpointPage = new MidpointWizardPage(this);
    for (int m = 0; m < 2; ++m)
        m_recordPages[m] = new RecordWizardPage(this, m);
    m_resultPage = new ResultWizardPage(this);
    m_finishPage = new FinishWizardPage(this);
    setPage(IdsPage, m_idsPage);
    setPage(MidpointPage, m_midpointPage);
    setPage(RecordMotor1Page, m_recordPages[0]);
    setPage(RecordMotor2Page, m_recordPages[1]);
    setPage(ResultPage, m_resultPage);
    setPage(FinishPage, m_finishPage);

    // The side: the emergency stop, the link, the last message.
    m_stop->setObjectName(QStringLiteral("wizardEmergencyStop"));
    m_stop->setToolTip(tr("Torque off on every servo; Resume in the Control workspace"));
    m_stop->setStyleSheet(QStringLiteral("QPushButton { background: #c62828; color: white; font-weight: bold; "
                                         "padding: 10px 12px; }"));
    m_stop->setFocusPolicy(Qt::NoFocus);
    connect(m_stop, &QPushButton::clicked, this, [this] {
        Q_EMIT emergencyStopRequested();
        for (int m = 0; m < 2; ++m)
            showTorque(m, false);
        say(tr("Emergency stop: switching torque off. Resume in the Control workspace to move again."), true);
    });
    auto *escape = new QShortcut(QKeySequence(Qt::Key_Escape), this);
    escape->setContext(Qt::WindowShortcut); // before QDialog's Esc = close
    connect(escape, &QShortcut::activated, m_stop, &QPushButton::click);
    m_link->setObjectName(QStringLiteral("wizardLink"));
    m_message->setObjectName(QStringLiteral("wizardMessage"));
    auto *side = new QWidget;
    side->setFixedWidth(220);
    auto *sideLayout = new QVBoxLayout(side);
    sideLayout->addWidget(m_stop);
    sideLayout->addWidget(m_link);
    sideLayout->addWidget(m_message);
    sideLayout->addStretch();
    setSideWidget(side);

    if (m_bus) {
        connect(m_bus, &BusWorker::connected, this, [this] { setLinkUp(true); });
        connect(m_bus, &BusWorker::disconnected, this, [this](const QString &why) { setLinkUp(false, why); });
        connect(m_bus, &BusWorker::servosFound, this, &CalibrationWizard::onServosFound);
        connect(m_bus, &BusWorker::samples, this, &CalibrationWizard::onSamples);
        connect(m_bus, &BusWorker::commandFailed, this, [this](const QString &text) {
            m_scanning = false;         // e.g. "Not connected": no servosFound will follow
            say(text, true);
            refreshPages();
        });
        connect(m_bus, &BusWorker::emergencyStopDone, this, [this](bool, const QString &text) {
            for (int m = 0; m < 2; ++m)
                showTorque(m, false);
            say(text, true);
        });
        connect(m_bus, &BusWorker::idChangeDone, this, [this](int, int newId, bool ok, const QString &text) {
            say(text, !ok);
            if (!ok)
                return refreshPages();
            for (int m = 0; m < 2; ++m)
                if (m_motorIds[m] == newId)
                    m_idConfirmed[m] = true;
            scan(); // show what answers now
        });
        connect(m_bus, &BusWorker::midpointDone, this, [this](int id, bool ok, const QString &text) {
            say(text, !ok);
            for (int m = 0; m < 2; ++m)
                if (ok && m_motorIds[m] == id)
                    m_midpointDone[m] = true;
            refreshPages();
        });
    }
    setLinkUp(linkUp && m_bus);
    resize(940, 560);
}

template<typename F>
void CalibrationWizard::onBus(F call)
{
    if (!m_hand)
        return;
    m_hand->submit(BusPriority::Wizard, [call](BusSession &s) { call(s); }, QStringLiteral("wizard"));
}

BusWorker *CalibrationWizard::busWorker() const
{
    return m_bus;
}

double CalibrationWizard::referenceTheta(int motor) const
{
    return m_resultPage->referenceTheta(motor);
}

Result<MotorCalibration> CalibrationWizard::build(int motor) const
{
    if (m_extension[motor] < 0 || m_flexion[motor] < 0)
        return Error{tr("record extension and flexion first")};
    CalibrationRecord r;
    r.id = m_motorIds[motor];
    r.extensionStep = m_extension[motor];
    r.flexionStep = m_flexion[motor];
    r.referenceTheta = referenceTheta(motor);
    return calibrationFromRecord(r);
}

std::optional<MotorCalibration> CalibrationWizard::result(int motor) const
{
    const auto c = build(motor);
    return c ? std::optional<MotorCalibration>(*c) : std::nullopt;
}

QString CalibrationWizard::resultError(int motor) const
{
    const auto c = build(motor);
    return c ? QString() : c.errorString();
}

void CalibrationWizard::scan()
{
    if (!m_linkUp)
        return;
    m_scanning = true;
    refreshPages();
    onBus([](BusSession &s) {
        s.stopPolling();
        s.scan(0, 253);
    });
}

void CalibrationWizard::changeId(int oldId, int newId)
{
    if (!m_linkUp)
        return;
    if (oldId == newId) {
        for (int m = 0; m < 2; ++m)
            if (m_motorIds[m] == newId)
                m_idConfirmed[m] = true;
        say(tr("Servo %1 has that ID already.").arg(oldId));
        return refreshPages();
    }
    say(tr("Changing servo %1 to ID %2…").arg(oldId).arg(newId));
    onBus([oldId, newId](BusSession &s) { s.changeId(oldId, newId); });
}

void CalibrationWizard::torqueOff(int motor)
{
    setTorque(motor, false);
    say(tr("Motor %1: torque off. Move the lever to the middle of its travel and hold it still.").arg(motor + 1));
    refreshPages();
}

void CalibrationWizard::setTorque(int motor, bool on)
{
    if (!m_linkUp)
        return;
    const int id = m_motorIds[motor];
    onBus([id, on](BusSession &s) { s.setTorque(id, on); });
    showTorque(motor, on);
    Q_EMIT torqueRequested(motor, on);
}

void CalibrationWizard::calibrateMidpoint(int motor)
{
    if (!m_linkUp)
        return;
    const int id = m_motorIds[motor];
    say(tr("Motor %1: mid-point calibration…").arg(motor + 1));
    onBus([id](BusSession &s) { s.calibrateMidpoint(id); });
}

void CalibrationWizard::jog(int motor, int delta)
{
    if (!m_linkUp)
        return;
    if (m_present[motor] < 0)
        return say(tr("No position from motor %1 yet.").arg(motor + 1), true);
    const int id = m_motorIds[motor];
    // From the goal the servo holds (read by the bus); soft limits checked there.
    onBus([id, delta](BusSession &s) { s.jog(id, delta); });
}

void CalibrationWizard::record(int motor, bool flexion)
{
    if (m_present[motor] < 0)
        return say(tr("No position from motor %1 yet.").arg(motor + 1), true);
    (flexion ? m_flexion : m_extension)[motor] = m_present[motor];
    say(flexion ? tr("Motor %1: flexion recorded at step %2.").arg(motor + 1).arg(m_present[motor])
                : tr("Motor %1: extension recorded at step %2.").arg(motor + 1).arg(m_present[motor]));
    refreshPages();
}

void CalibrationWizard::save()
{
    const auto a = result(0), b = result(1);
    if (!a || !b)
        return say(tr("Nothing to save: %1").arg(resultError(a ? 1 : 0)), true);
    m_saved = {*a, *b};
    m_calibrations = m_saved;
    Q_EMIT calibrationsReady(m_saved);
    say(tr("Calibration saved into the design: motor 1 limits %1…%2, motor 2 limits %3…%4.")
            .arg(a->minStep).arg(a->maxStep).arg(b->minStep).arg(b->maxStep));
    refreshPages();
}

void CalibrationWizard::driveDesign(bool flexion, double overFlex)
{
    if (!m_linkUp || !m_haveStroke || !m_finishPage->upToDate())
        return;
    QList<int> ids, goals;
    int ext[2] = {0, 0}, flex[2] = {0, 0};
    for (int m = 0; m < 2; ++m) {
        const auto g = motorPoses(m_saved[m], m_stroke, overFlex);
        if (!g)
            return say(tr("Apply design refused: %1").arg(g.errorString()), true);
        ext[m] = g->extension;
        flex[m] = g->flexion;
        ids << m_saved[m].id;
        goals << (flexion ? g->flexion : g->extension);
    }
    for (int m = 0; m < 2; ++m)
        Q_EMIT designStepsChanged(m, ext[m], flex[m]);
    // Torque on first (goal := present, nothing jumps), then both goals in one sync write;
    // the bus checks them against the saved soft limits once more.
    std::vector<GoalCommand> commands;
    for (qsizetype i = 0; i < ids.size(); ++i)
        commands.push_back({ids[i], goals[i]});
    onBus([commands](BusSession &s) {
        for (const GoalCommand &g : commands)
            s.setTorque(g.id, true);
        s.setGoals(commands);
    });
    for (int m = 0; m < 2; ++m) {
        showTorque(m, true);
        Q_EMIT torqueRequested(m, true);
    }
    if (!flexion)
        m_finishPage->setDrivenExtension(true);
    say(flexion ? tr("Flexing to θ_A0 + Δθ_A + %1°: goals %2, %3.").arg(overFlex * kDeg, 0, 'f', 1).arg(goals[0]).arg(goals[1])
                : tr("Driving to θ_A0 = %1°: goals %2, %3.").arg(m_stroke.thetaA0 * kDeg, 0, 'f', 1).arg(goals[0]).arg(goals[1]));
    refreshPages();
}

void CalibrationWizard::showTorque(int motor, bool on)
{
    m_torqueOn[motor] = on;
    m_recordPages[motor]->setTorqueShown(on);
    m_midpointPage->refresh();
}

void CalibrationWizard::showServoTorque(int id, bool on)
{
    for (int m = 0; m < 2; ++m)
        if (m_motorIds[m] == id)
            showTorque(m, on);
}

double CalibrationWizard::overFlex() const
{
    return m_finishPage->overFlex();
}

QString CalibrationWizard::designFitWarning(int motor) const
{
    if (!m_haveStroke)
        return {};
    const auto c = build(motor);
    if (!c)
        return {}; // nothing recorded yet, or refused for its own reason (shown on the result page)
    const auto goals = motorPoses(*c, m_stroke, overFlex());
    if (goals)
        return {};
    const double travel = std::abs(c->stepToTheta(m_flexion[motor]) - c->thetaRef);
    const double needed = m_stroke.deltaThetaA + overFlex();
    if (travel < needed)
        return tr("The recorded travel %1° is shorter than the design's stroke plus over-flex (%2° + %3° = %4°): "
                  "Apply design will be refused (%5). Jog further onto the palm and record flexion again, or lower "
                  "the over-flex on the last page.")
            .arg(travel * kDeg, 0, 'f', 1)
            .arg(m_stroke.deltaThetaA * kDeg, 0, 'f', 1)
            .arg(overFlex() * kDeg, 0, 'f', 1)
            .arg(needed * kDeg, 0, 'f', 1)
            .arg(goals.errorString());
    return tr("Apply design will be refused: %1").arg(goals.errorString());
}

void CalibrationWizard::setLinkUp(bool up, const QString &why)
{
    m_linkUp = up;
    if (!up) {
        m_scanning = false;
        m_present[0] = m_present[1] = -1;
        m_link->setStyleSheet(kErrorStyle);
        m_link->setText(tr("Not connected%1. The bus steps are disabled; reconnect in the Control workspace "
                           "(what was recorded is kept).")
                            .arg(why.isEmpty() ? QString() : QStringLiteral(": ") + why));
        for (int m = 0; m < 2; ++m)
            showTorque(m, false); // the bus switched torque off where the link still allowed it
    } else {
        m_link->setStyleSheet(QString());
        m_link->setText(tr("Connected to the hand."));
    }
    refreshPages();
}

void CalibrationWizard::onServosFound(const QList<ServoInfo> &servos)
{
    m_scanning = false;
    m_scanned = true;
    m_found = servos;
    for (const ServoInfo &s : servos)
        for (int m = 0; m < 2; ++m)
            if (s.id == m_motorIds[m])
                m_idConfirmed[m] = true;
    m_idsPage->refreshFound();
    refreshPages();
}

void CalibrationWizard::onSamples(const QList<LogRow> &rows)
{
    if (rows.isEmpty() || !m_linkUp)
        return;
    bool changed = false;
    for (const ServoSample &s : rows.last().servos)
        for (int m = 0; m < 2; ++m)
            if (s.ok && s.id == m_motorIds[m] && m_present[m] != s.position) {
                m_present[m] = s.position;
                changed = true;
            }
    if (!changed)
        return;
    m_midpointPage->refresh();
    for (RecordWizardPage *p : m_recordPages)
        p->refresh();
}

void CalibrationWizard::say(const QString &text, bool error)
{
    m_message->setStyleSheet(error ? kErrorStyle : QString());
    m_message->setText(text);
    Q_EMIT message(text);
}

void CalibrationWizard::refreshPages()
{
    m_idsPage->refresh();
    m_midpointPage->refresh();
    for (RecordWizardPage *p : m_recordPages)
        p->refresh();
    m_resultPage->refresh();
    m_finishPage->refresh();
}

} // namespace dextra
