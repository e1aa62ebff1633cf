// SPDX-License-Identifier: GPL-3.0-or-later
#include "design/designmapview.h"

#include "design/designmodel.h"
#include "common/readouthost.h"
#include "common/units.h"

#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QImage>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace dextra {

namespace {

// Margins of the heat map inside its widget: room for the tick labels, titles and colour scale.
constexpr int kLeft = 58, kRight = 78, kTop = 10, kBottom = 40;
const QColor kPending(0xe9, 0xec, 0xef);
const QColor kNoValue(0xad, 0xb5, 0xbd);

/// Viridis (perceptually uniform, readable in grey and by most colour-blind eyes) at t ∈ [0, 1].
QColor viridis(double t)
{
    static const QColor stops[] = {QColor(0x44, 0x01, 0x54), QColor(0x3b, 0x52, 0x8b), QColor(0x21, 0x91, 0x8c),
                                   QColor(0x5e, 0xc9, 0x62), QColor(0xfd, 0xe7, 0x25)};
    t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * 4;
    const int i = std::min(3, int(t));
    const double f = t - i;
    const QColor &a = stops[i], &b = stops[i + 1];
    return QColor::fromRgbF(float(a.redF() + f * (b.redF() - a.redF())), float(a.greenF() + f * (b.greenF() - a.greenF())),
                            float(a.blueF() + f * (b.blueF() - a.blueF())));
}

/// A result in display units: what the colour scale's labels show.
double displayValue(MapResult r, double v)
{
    switch (r) {
    case MapResult::DeltaThetaA: return units::toAngle(v, AngleUnit::Degrees);
    case MapResult::StrokeTime: return v * 1000;
    default: return v;
    }
}

QString resultTitle(MapResult r)
{
    switch (r) {
    case MapResult::CostJ: return DesignMapView::tr("cost J");
    case MapResult::DeltaThetaA: return DesignMapView::tr("Δθ_A (°)");
    case MapResult::StrokeTime: return DesignMapView::tr("stroke time (ms)");
    case MapResult::ForceMargin: return DesignMapView::tr("force margin (×)");
    case MapResult::Feasibility: return DesignMapView::tr("feasible (1: closes)");
    }
    return {};
}

} // namespace

/// The painted map: cells, axes, colour scale and the current design's marker; clicks pick cells.
class DesignMapHeat : public QWidget
{
public:
    DesignMapHeat(DesignMapView *view, DesignModel *model)
        : QWidget(view)
        , m_view(view)
        , m_model(model)
    {
        setObjectName(QStringLiteral("designMapHeat"));
        setMinimumSize(260, 200);
        setCursor(Qt::CrossCursor);
    }

    QRect plotRect() const { return rect().adjusted(kLeft, kTop, -kRight, -kBottom); }

    /// The cell under `p`, or {-1, -1} outside the plot.
    QPoint cellAt(QPoint p) const
    {
        const QRect r = plotRect();
        if (!m_view->m_map || !r.contains(p))
            return {-1, -1};
        const DesignMapSpec &s = m_view->m_map->spec;
        const int ix = std::clamp(int(double(p.x() - r.left()) / r.width() * s.x.size), 0, s.x.size - 1);
        const int iy = std::clamp(int(double(r.bottom() - p.y()) / r.height() * s.y.size), 0, s.y.size - 1);
        return {ix, iy};
    }

    QPoint cellCentre(int ix, int iy) const
    {
        const QRect r = plotRect();
        const DesignMapSpec &s = m_view->m_spec;
        return {r.left() + int((ix + 0.5) * r.width() / s.x.size), r.bottom() - int((iy + 0.5) * r.height() / s.y.size)};
    }

protected:
    void mousePressEvent(QMouseEvent *e) override
    {
        const QPoint cell = cellAt(e->position().toPoint());
        if (e->button() == Qt::LeftButton && cell.x() >= 0)
            m_view->clicked(cell.x(), cell.y());
    }

    void paintEvent(QPaintEvent *) override
    {
        QPainter p(this);
        p.fillRect(rect(), palette().window());
        const QRect r = plotRect();
        if (!m_view->m_map || r.width() < 10 || r.height() < 10) {
            p.drawText(rect(), Qt::AlignCenter, DesignMapView::tr("Computing the map…"));
            return;
        }
        const DesignMap &m = *m_view->m_map;
        const DesignMapSpec &s = m.spec;
        const auto [lo, hi] = m.range();
        const double span = hi > lo ? hi - lo : 1;
        // One pixel per cell, scaled up without smoothing: each cell stays a sharp square.
        QImage image(s.x.size, s.y.size, QImage::Format_RGB32);
        for (int iy = 0; iy < s.y.size; ++iy) {
            for (int ix = 0; ix < s.x.size; ++ix) {
                const size_t i = size_t(m.displayIndex(ix, iy));
                QColor c = kPending;
                if (m.states[i] == CellState::Feasible)
                    c = viridis((m.values[i] - lo) / span);
                else if (m.states[i] == CellState::Infeasible)
                    c = kNoValue;
                image.setPixel(ix, s.y.size - 1 - iy, c.rgb());
            }
        }
        p.drawImage(r, image);
        p.setPen(palette().windowText().color());
        p.drawRect(r.adjusted(0, 0, -1, -1));

        // Axes: ends and middle of each range in mm, the variables as titles.
        const QFontMetrics fm(font());
        for (int k = 0; k <= 2; ++k) {
            const double fx = s.x.lower + (s.x.upper - s.x.lower) * k / 2;
            const int px = r.left() + r.width() * k / 2;
            const QString tx = units::number(units::toMm(fx), 1);
            p.drawText(QRect(px - 40, r.bottom() + 2, 80, fm.height()), Qt::AlignHCenter | Qt::AlignTop, tx);
            const double fy = s.y.lower + (s.y.upper - s.y.lower) * k / 2;
            const int py = r.bottom() - r.height() * k / 2;
            p.drawText(QRect(0, py - fm.height() / 2, kLeft - 4, fm.height()), Qt::AlignRight | Qt::AlignVCenter,
                       units::number(units::toMm(fy), 1));
        }
        p.drawText(QRect(r.left(), r.bottom() + 2 + fm.height(), r.width(), fm.height()), Qt::AlignHCenter,
                   DesignMapView::tr("%1 (mm)").arg(variableName(s.x.variable)));
        p.save();
        p.translate(12, r.center().y());
        p.rotate(-90);
        p.drawText(QRect(-r.height() / 2, -fm.height() / 2, r.height(), fm.height()), Qt::AlignCenter,
                   DesignMapView::tr("%1 (mm)").arg(variableName(s.y.variable)));
        p.restore();

        // Colour scale: low at the bottom, high at the top, labelled in display units.
        const QRect scale(r.right() + 12, r.top(), 14, r.height());
        for (int y = 0; y < scale.height(); ++y)
            p.fillRect(QRect(scale.left(), scale.bottom() - y, scale.width(), 1),
                       viridis(double(y) / std::max(1, scale.height() - 1)));
        p.drawRect(scale.adjusted(0, 0, -1, -1));
        const int digits = s.result == MapResult::StrokeTime || s.result == MapResult::DeltaThetaA ? 1 : 3;
        p.drawText(QRect(scale.right() + 3, scale.top(), kRight - 30, fm.height()), Qt::AlignLeft,
                   units::number(displayValue(s.result, hi), digits));
        p.drawText(QRect(scale.right() + 3, scale.bottom() - fm.height(), kRight - 30, fm.height()), Qt::AlignLeft,
                   units::number(displayValue(s.result, lo), digits));

        // The current design, where it lies (not snapped to a cell).
        const Geometry &g = m_model->design().geometry;
        const double cx = (variableValue(g, s.x.variable) - s.x.lower) / (s.x.upper - s.x.lower);
        const double cy = (variableValue(g, s.y.variable) - s.y.lower) / (s.y.upper - s.y.lower);
        if (cx >= 0 && cx <= 1 && cy >= 0 && cy <= 1) {
            const QPointF at(r.left() + cx * r.width(), r.bottom() - cy * r.height());
            p.setRenderHint(QPainter::Antialiasing);
            p.setBrush(Qt::NoBrush);
            p.setPen(QPen(Qt::white, 4));
            p.drawEllipse(at, 6, 6);
            p.setPen(QPen(Qt::black, 2));
            p.drawEllipse(at, 6, 6);
        }
    }

private:
    DesignMapView *m_view;
    DesignModel *m_model;
};

MapAxis DesignMapView::axisAround(DesignVariable v, double value, int size)
{
    MapAxis a;
    a.variable = v;
    a.size = size;
    if (v == DesignVariable::L) {
        // L is an offset that may be 0 or negative: a fixed span around it.
        a.lower = value - 0.03;
        a.upper = value + 0.03;
    } else {
        a.lower = 0.5 * std::abs(value);
        a.upper = 1.5 * std::abs(value);
        if (!(a.upper > a.lower)) {
            a.lower = 0.001;
            a.upper = 0.2;
        }
    }
    return a;
}

DesignMapView::DesignMapView(DesignModel *model, QWidget *parent)
    : QWidget(parent)
    , m_model(model)
    , m_x(new QComboBox(this))
    , m_y(new QComboBox(this))
    , m_result(new QComboBox(this))
    , m_size(new QSpinBox(this))
    , m_recentre(new QPushButton(tr("Centre on design"), this))
    , m_cancel(new QPushButton(tr("Cancel"), this))
    , m_progress(new QProgressBar(this))
    , m_status(new QLabel(this))
    , m_heat(nullptr)
{
    m_heat = new DesignMapHeat(this, model);
    m_x->setObjectName(QStringLiteral("mapXVariable"));
    m_y->setObjectName(QStringLiteral("mapYVariable"));
    m_result->setObjectName(QStringLiteral("mapResult"));
    m_size->setObjectName(QStringLiteral("mapSize"));
    m_recentre->setObjectName(QStringLiteral("mapRecentre"));
    m_cancel->setObjectName(QStringLiteral("mapCancel"));
    m_progress->setObjectName(QStringLiteral("mapProgress"));
    m_status->setObjectName(QStringLiteral("mapStatus"));
    for (int i = 0; i < kDesignVariableCount; ++i) {
        m_x->addItem(variableName(DesignVariable(i)), i);
        m_y->addItem(variableName(DesignVariable(i)), i);
    }
    for (MapResult r : {MapResult::StrokeTime, MapResult::ForceMargin, MapResult::CostJ, MapResult::DeltaThetaA,
                        MapResult::Feasibility})
        m_result->addItem(resultTitle(r), int(r));
    m_size->setRange(4, DesignMapLimits::maxSize);
    m_size->setValue(50);
    m_size->setSuffix(tr(" cells"));
    m_size->setToolTip(tr("Cells per axis (each one the optimal stroke of its design)"));
    m_progress->setRange(0, 1000);
    m_progress->setTextVisible(false);
    m_progress->setMaximumWidth(120);
    m_cancel->setEnabled(false);
    m_status->setWordWrap(true);

    auto *controls = new QGridLayout;
    controls->addWidget(new QLabel(tr("x"), this), 0, 0);
    controls->addWidget(m_x, 0, 1);
    controls->addWidget(new QLabel(tr("y"), this), 0, 2);
    controls->addWidget(m_y, 0, 3);
    controls->addWidget(new QLabel(tr("Show"), this), 0, 4);
    controls->addWidget(m_result, 0, 5);
    controls->addWidget(m_size, 0, 6);
    controls->setColumnStretch(5, 1);
    auto *bottom = new QHBoxLayout;
    // The status changes with every level of a map: hosted, it repaints alone instead of laying
    // out the dock and the main window each time (a drag recomputes the map on every move).
    bottom->addWidget(new ReadoutHost(m_status, this), 1);
    bottom->addWidget(m_progress);
    bottom->addWidget(m_cancel);
    bottom->addWidget(m_recentre);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addLayout(controls);
    layout->addWidget(m_heat, 1);
    layout->addLayout(bottom);

    const Geometry &g = m_model->design().geometry;
    m_spec.x = axisAround(DesignVariable::RA, g.rA, m_size->value());
    m_spec.y = axisAround(DesignVariable::H, g.h, m_size->value());
    m_spec.result = MapResult::StrokeTime;
    m_updatingControls = true;
    m_x->setCurrentIndex(int(m_spec.x.variable));
    m_y->setCurrentIndex(int(m_spec.y.variable));
    m_updatingControls = false;

    for (QComboBox *box : {m_x, m_y, m_result})
        connect(box, &QComboBox::currentIndexChanged, this, &DesignMapView::specFromControls);
    connect(m_size, &QSpinBox::editingFinished, this, &DesignMapView::specFromControls);
    connect(m_recentre, &QPushButton::clicked, this, &DesignMapView::recentre);
    connect(m_cancel, &QPushButton::clicked, this, &DesignMapView::cancel);
    connect(m_model, &DesignModel::stateChanged, this, &DesignMapView::requestMap);
    m_job.onProgress([this](int permille) { m_progress->setValue(permille); });
    m_job.onPartial([this](const DesignMap &level) { deliver(level); });
    m_job.onFinished([this](const Result<DesignMap> &) { updateStatus(); });
}

QPoint DesignMapView::cellCentre(int ix, int iy) const
{
    return static_cast<DesignMapHeat *>(m_heat)->cellCentre(ix, iy);
}

void DesignMapView::setSpec(const DesignMapSpec &spec)
{
    m_spec = spec;
    m_updatingControls = true;
    m_x->setCurrentIndex(int(spec.x.variable));
    m_y->setCurrentIndex(int(spec.y.variable));
    m_result->setCurrentIndex(m_result->findData(int(spec.result)));
    m_size->setValue(spec.x.size);
    m_updatingControls = false;
    requestMap();
}

void DesignMapView::specFromControls()
{
    if (m_updatingControls)
        return;
    const auto x = DesignVariable(m_x->currentData().toInt());
    auto y = DesignVariable(m_y->currentData().toInt());
    if (x == y) {
        // One variable on both axes is no map: the other axis takes the variable x gave up.
        y = m_spec.x.variable != x ? m_spec.x.variable : m_spec.y.variable;
        m_updatingControls = true;
        m_y->setCurrentIndex(int(y));
        m_updatingControls = false;
    }
    const Geometry &g = m_model->design().geometry;
    const int size = m_size->value();
    DesignMapSpec next = m_spec;
    next.x = x == m_spec.x.variable ? m_spec.x : axisAround(x, variableValue(g, x), size);
    next.y = y == m_spec.y.variable ? m_spec.y : axisAround(y, variableValue(g, y), size);
    next.x.size = next.y.size = size;
    next.result = MapResult(m_result->currentData().toInt());
    if (next == m_spec)
        return;
    m_spec = next;
    requestMap();
}

void DesignMapView::recentre()
{
    const Geometry &g = m_model->design().geometry;
    DesignMapSpec next = m_spec;
    next.x = axisAround(m_spec.x.variable, variableValue(g, m_spec.x.variable), m_spec.x.size);
    next.y = axisAround(m_spec.y.variable, variableValue(g, m_spec.y.variable), m_spec.y.size);
    m_spec = next;
    requestMap();
}

void DesignMapView::cancel()
{
    if (m_job.isRunning()) {
        m_userCancelled = true;
        m_job.cancel();
    }
}

void DesignMapView::setActive(bool active)
{
    m_active = active;
    if (active)
        requestMap();
}

void DesignMapView::requestMap()
{
    if (!m_active)
        return; // setActive() asks again
    const Design &d = m_model->design();
    // The marker moves on every change; the map only when it no longer is this design's.
    m_heat->update();
    if (m_job.isRunning()) {
        // A newer request supersedes the run: it stops at its next chunk, the new one waits for it.
        if (m_runSpec == m_spec && sameMapBasis(m_runBasis, d, m_spec))
            updateStatus();
        else
            start();
        return;
    }
    const bool done = m_map && m_map->spec == m_spec && sameMapBasis(m_map->basis, d, m_spec) && m_map->complete();
    // What the user cancelled stays cancelled until they ask for another map.
    const bool refused = m_userCancelled && m_runSpec == m_spec && sameMapBasis(m_runBasis, d, m_spec);
    if (done || refused) {
        updateStatus();
        return;
    }
    start();
}

void DesignMapView::start()
{
    const Design basis = m_model->design();
    const DesignMapSpec spec = m_spec;
    if (Status ok = validateDesignMapSpec(spec); !ok) {
        m_job.discard(); // a run of the spec before would show a map the user no longer asks for
        m_cancel->setEnabled(false);
        m_status->setText(ok.errorString());
        return;
    }
    m_userCancelled = false;
    m_runBasis = basis;
    m_runSpec = spec;
    ++m_runsStarted;
    m_progress->setValue(0);
    m_job.start([basis, spec](auto &run) {
        DesignMapOptions options;
        options.cancel = run.cancelFlag();
        options.progress = [&run](int done, int total) {
            run.progress(int(1000.0 * done / std::max(1, total)));
            return true;
        };
        options.level = [&run](const DesignMap &level) { run.partial(level); };
        return computeDesignMap(basis, spec, options);
    });
    updateStatus();
}

void DesignMapView::deliver(const DesignMap &map)
{
    m_map = map;
    m_heat->update();
    updateStatus();
    Q_EMIT mapUpdated();
}

void DesignMapView::clicked(int ix, int iy)
{
    if (!m_map)
        return;
    Design d = m_model->design();
    variableRef(d.geometry, m_map->spec.x.variable) = m_map->spec.x.valueAt(ix);
    variableRef(d.geometry, m_map->spec.y.variable) = m_map->spec.y.valueAt(iy);
    m_model->applyDesign(d, tr("Move on the design map"));
    m_model->finishEdit();
}

void DesignMapView::updateStatus()
{
    const bool running = m_job.isRunning();
    m_cancel->setEnabled(running);
    if (!running)
        m_progress->setValue(m_map && m_map->complete() ? 1000 : m_progress->value());
    if (!m_map) {
        m_status->setText(running ? tr("Computing…") : QString());
        return;
    }
    const DesignMap &m = *m_map;
    int valid = 0;
    for (CellState s : m.states)
        valid += s == CellState::Feasible ? 1 : 0;
    const Geometry &g = m_model->design().geometry;
    const double x = variableValue(g, m.spec.x.variable), y = variableValue(g, m.spec.y.variable);
    const bool inside = x >= m.spec.x.lower && x <= m.spec.x.upper && y >= m.spec.y.lower && y <= m.spec.y.upper;
    QString text = m.complete() ? tr("%1 × %2 designs, %3 with a value; click one to move there.")
                                      .arg(m.spec.x.size).arg(m.spec.y.size).arg(valid)
                                : tr("Refining (every %1th cell so far)…").arg(m.stride > 0 ? m.stride : 8);
    if (!inside)
        text += QLatin1Char(' ') + tr("The current design lies outside the map: Centre on design.");
    if (!running && m_userCancelled)
        text = m.spec == m_spec && sameMapBasis(m.basis, m_model->design(), m_spec)
                   ? tr("Cancelled: the map is unfinished.")
                   : tr("Cancelled: the map shown is the one before.");
    m_status->setText(text);
}

} // namespace dextra
