// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "common/units.h"

#include <QWidget>

namespace dextra {

class DesignModel;
class PlotWidget;

/**
 * Required against available tendon tension along the shown stroke: what the
 * fingers need at the lever tip (preload + stiffness·pulled, times the capstan's e^{μ·wrap}) and
 * what the servo holds there at stall, τ_s/(R_A·cos φ). Their ratio is the force margin; where the
 * curves cross the servo stalls. Both curves come from the model's analysis (predictLoad()).
 * GUI thread only.
 */
class TensionPlot : public QWidget
{
    Q_OBJECT

public:
    explicit TensionPlot(DesignModel *model, QWidget *parent = nullptr);

    PlotWidget *plot() const { return m_plot; }
    void setAngleUnit(AngleUnit unit);
    int requiredSeries() const { return m_required; }
    int availableSeries() const { return m_available; }

public Q_SLOTS:
    void refresh();

private:
    DesignModel *m_model;
    PlotWidget *m_plot;
    AngleUnit m_unit = AngleUnit::Degrees;
    int m_required = -1;
    int m_available = -1;
};

} // namespace dextra
