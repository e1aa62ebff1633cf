// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "common/units.h"

#include <QElapsedTimer>
#include <QWidget>

#include <array>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QSpinBox;

namespace dextra {

class DesignModel;
struct Design;

/**
 * Every design value in a spin box (mm and degrees shown, SI stored), bound both ways with the
 * model: an edit is one undo step (repeated steps of the same field within a second merge), a
 * model change (drag, undo, open) updates the boxes without echoing back. Also shows the
 * core's result for the current stroke. GUI thread only.
 */
class ParameterPanel : public QWidget
{
    Q_OBJECT

public:
    enum Field {
        RA, RB, H, L, StartAngle, TargetPull, Gamma, ThetaMin, ThetaMax, MaxStroke, MinClearance, Step,
        DoubleFieldCount
    };

    explicit ParameterPanel(DesignModel *model, QWidget *parent = nullptr);

    QDoubleSpinBox *spinBox(Field f) const { return m_spins.at(size_t(f)); }
    QSpinBox *candidatesBox() const { return m_candidates; }
    QComboBox *solverBox() const { return m_solver; }
    QCheckBox *optimalStartBox() const { return m_optimalStart; }

    void setAngleUnit(AngleUnit unit);
    /// The box with the core's numbers for the current stroke; the window may place it elsewhere.
    QWidget *resultBox() const { return m_resultBox; }
    /// Why the last typed value was refused (empty when none was).
    QString refusal() const;

    // The load model: servo, supply, finger set, capstan friction.
    QComboBox *servoBox() const { return m_servoModel; }
    QDoubleSpinBox *voltageBox() const { return m_voltage; }
    QComboBox *fingerSetBox() const { return m_fingerSet; }
    QDoubleSpinBox *frictionBox() const { return m_friction; }

public Q_SLOTS:
    void syncFromModel();

private:
    void commitDouble(Field f, double shown);
    void updateOptimumLine();
    bool isAngle(Field f) const;
    QWidget *buildLoadGroup();
    void syncLoadFromModel();
    void applyLoadEdit(const Design &d, const QString &text);
    QString loadResultText() const;

    DesignModel *m_model;
    AngleUnit m_unit = AngleUnit::Degrees;
    std::array<QDoubleSpinBox *, DoubleFieldCount> m_spins{};
    QSpinBox *m_candidates;
    QComboBox *m_solver;
    QCheckBox *m_optimalStart;
    QLabel *m_result;
    QLabel *m_optimum = nullptr; ///< the closed-form optimum in two fixed lines (updateOptimumLine)
    QLabel *m_loadResult = nullptr; ///< the load-aware prediction, two fixed lines
    QComboBox *m_servoModel = nullptr;
    QDoubleSpinBox *m_voltage = nullptr;
    QComboBox *m_fingerSet = nullptr;
    QDoubleSpinBox *m_friction = nullptr;
    QLabel *m_problem = nullptr;
    QLabel *m_refusal; ///< why a typed value was refused (out of range), until the next edit
    QWidget *m_resultBox = nullptr;
    QElapsedTimer m_lastEdit;
    int m_lastField = -1;
    bool m_syncing = false;
};

} // namespace dextra
