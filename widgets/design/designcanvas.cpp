// SPDX-License-Identifier: GPL-3.0-or-later
#include "design/designcanvas.h"

#include "design/designmodel.h"
#include "common/units.h"

#include <QGraphicsEllipseItem>
#include <QGraphicsLineItem>
#include <QGraphicsPathItem>
#include <QGraphicsScene>
#include <QStaticText>
#include <QImage>
#include <QMouseEvent>
#include <QPainter>
#include <QSaveFile>
#include <QScrollBar>
#include <QSvgGenerator>
#include <QVarLengthArray>
#include <QWheelEvent>

#include <algorithm>
#include <limits>
#include <cmath>
#include <numbers>

namespace dextra {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kHandleRadiusPx = 6.0;
constexpr double kHandlePickPx = 11.0;
constexpr double kMinLength = 1e-4;      ///< m: handles cannot shrink a length below 0.1 mm
constexpr double kRimHandleAngle = 3 * kPi / 4;
constexpr double kSceneHalfSize = 20000; ///< mm: room to pan

const QColor kLeverColour(0x1c, 0x3d, 0x5a);
const QColor kTendonColour(0xc2, 0x25, 0x5c);
const QColor kWarningColour(0xe8, 0x59, 0x0c);
const QColor kPulleyFill(0xe9, 0xec, 0xef);
const QColor kPulleyLine(0x49, 0x50, 0x57);
const QColor kHandleColour(0x19, 0x71, 0xc2);
const QColor kGhostColour(0x86, 0x8e, 0x96);
const QColor kPreviewColour(0x2f, 0x9e, 0x44);
const QColor kMeasuredColour(0x8e, 0x44, 0xad); // the live twin: what the hand really does
const QColor kChordColour(0x0c, 0x85, 0x99);    // the closed-form optimum's chord

QPen cosmeticPen(const QColor &c, double width, Qt::PenStyle style = Qt::SolidLine)
{
    QPen pen(c, width, style, Qt::RoundCap, Qt::RoundJoin);
    pen.setCosmetic(true);
    return pen;
}

double degrees(double radians)
{
    return radians * 180.0 / kPi;
}

QRectF circleRect(const Eigen::Vector2d &centre, double radius)
{
    const QPointF c = DesignCanvas::toScene(centre);
    const double r = units::toMm(radius);
    return {c.x() - r, c.y() - r, 2 * r, 2 * r};
}

/// Tendon of one pose: P_A → P_B, the wrap up to the pulley's right-most point, then a stub
/// upwards towards the finger. All points come from the core's Pose.
QPainterPath tendonPath(const Geometry &g, const Pose &p, double stubMetres)
{
    QPainterPath path;
    if (!p.valid)
        return path;
    path.moveTo(DesignCanvas::toScene(p.tip));
    path.lineTo(DesignCanvas::toScene(p.exit));
    path.arcTo(circleRect(g.pulleyCentre(), g.rB), degrees(p.thetaB), degrees(p.wrap));
    path.lineTo(DesignCanvas::toScene(g.pulleyCentre() + Eigen::Vector2d(g.rB, stubMetres)));
    return path;
}

} // namespace

namespace detail {

/**
 * A text label of fixed size on screen. Unlike QGraphicsSimpleTextItem, which lays its text out
 * again on every paint, it keeps a prepared QStaticText: the canvas repaints on every drag move.
 */
class LabelItem : public QGraphicsItem
{
public:
    explicit LabelItem(const QFont &font)
        : m_font(font)
    {
        m_text.setPerformanceHint(QStaticText::AggressiveCaching);
        m_text.setTextFormat(Qt::PlainText);
    }

    void setText(const QString &text)
    {
        if (text == m_text.text())
            return;
        prepareGeometryChange();
        m_text.setText(text);
        m_text.prepare(QTransform(), m_font);
    }
    QString text() const { return m_text.text(); }
    void setBrush(const QColor &colour)
    {
        if (colour != m_colour) {
            m_colour = colour;
            update();
        }
    }
    QRectF boundingRect() const override { return QRectF(QPointF(0, 0), m_text.size()); }
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *) override
    {
        painter->setFont(m_font);
        painter->setPen(m_colour);
        painter->drawStaticText(QPointF(0, 0), m_text);
    }

private:
    QFont m_font;
    QStaticText m_text;
    QColor m_colour{0x34, 0x3a, 0x40};
};

} // namespace detail

namespace {

detail::LabelItem *makeLabel(QGraphicsScene *scene, const QString &text, QPointF pixelOffset)
{
    auto *item = new detail::LabelItem(scene->font());
    scene->addItem(item);
    item->setText(text);
    item->setFlag(QGraphicsItem::ItemIgnoresTransformations);
    item->setTransform(QTransform::fromTranslate(pixelOffset.x(), pixelOffset.y()));
    item->setZValue(20);
    return item;
}

QGraphicsEllipseItem *makeHandle(QGraphicsScene *scene, const QString &tip)
{
    auto *item = scene->addEllipse(-kHandleRadiusPx, -kHandleRadiusPx, 2 * kHandleRadiusPx, 2 * kHandleRadiusPx,
                                   cosmeticPen(kHandleColour, 2), QBrush(Qt::white));
    item->setFlag(QGraphicsItem::ItemIgnoresTransformations);
    item->setZValue(30);
    item->setToolTip(tip);
    return item;
}

double finiteOr(double v, double fallback)
{
    return std::isfinite(v) ? v : fallback;
}

} // namespace

QPointF DesignCanvas::toScene(const Eigen::Vector2d &metres)
{
    return {units::toMm(metres.x()), -units::toMm(metres.y())};
}

Eigen::Vector2d DesignCanvas::fromScene(const QPointF &scene)
{
    return {units::fromMm(scene.x()), -units::fromMm(scene.y())};
}

DesignCanvas::DesignCanvas(DesignModel *model, QWidget *parent)
    : QGraphicsView(parent)
    , m_model(model)
    , m_scene(new QGraphicsScene(this))
{
    setObjectName(QStringLiteral("designCanvas"));
    setScene(m_scene);
    m_scene->setSceneRect(-kSceneHalfSize, -kSceneHalfSize, 2 * kSceneHalfSize, 2 * kSceneHalfSize);
    m_scene->setItemIndexMethod(QGraphicsScene::NoIndex); // everything moves on every edit
    setRenderHint(QPainter::Antialiasing);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setTransformationAnchor(QGraphicsView::NoAnchor);
    setResizeAnchor(QGraphicsView::AnchorViewCenter);
    setViewportUpdateMode(QGraphicsView::FullViewportUpdate); // the grid labels follow the view
    // drawBackground() fills every pixel: the viewport's own fill would only be painted over.
    viewport()->setAutoFillBackground(false);
    viewport()->setAttribute(Qt::WA_OpaquePaintEvent);
    setMouseTracking(true);
    setMinimumSize(320, 280);
    setBackgroundBrush(Qt::white);

    m_sector = m_scene->addPath({}, Qt::NoPen, QColor(0x86, 0x8e, 0x96, 70));
    m_ghost = m_scene->addPath({}, cosmeticPen(kGhostColour, 1.5, Qt::DashLine));
    m_ghost->setZValue(1);
    m_candidateItem = m_scene->addPath({}, cosmeticPen(QColor(0x2b, 0x8a, 0x3e), 2, Qt::DashDotLine));
    m_candidateItem->setZValue(1);
    m_pulley = m_scene->addEllipse({}, cosmeticPen(kPulleyLine, 1.5), kPulleyFill);
    m_pulley->setZValue(2);
    m_leverEnd = m_scene->addLine({}, cosmeticPen(kLeverColour, 2, Qt::DashLine));
    m_leverEnd->setZValue(3);
    m_tendonEnd = m_scene->addPath({}, cosmeticPen(QColor(0xc2, 0x25, 0x5c, 110), 1.5, Qt::DashLine));
    m_tendonEnd->setZValue(4);
    m_tendon = m_scene->addPath({}, cosmeticPen(kTendonColour, 2.2));
    m_tendon->setZValue(5);
    m_leverStart = m_scene->addLine({}, cosmeticPen(kLeverColour, 4));
    m_leverStart->setZValue(6);
    m_leverPreview = m_scene->addLine({}, cosmeticPen(kPreviewColour, 4));
    m_leverPreview->setZValue(7);
    m_tendonPreview = m_scene->addPath({}, cosmeticPen(kPreviewColour, 2.2));
    m_tendonPreview->setZValue(7);
    m_leverMeasured = m_scene->addLine({}, cosmeticPen(kMeasuredColour, 4));
    m_leverMeasured->setZValue(8);
    m_leverMeasured->setToolTip(tr("Measured on the hand"));
    m_tendonMeasured = m_scene->addPath({}, cosmeticPen(kMeasuredColour, 2.2));
    m_tendonMeasured->setZValue(8);
    m_leverMeasured->hide();
    m_tendonMeasured->hide();
    for (int i = 0; i < kMaxMeasuredStrokes; ++i) {
        m_measuredStroke[i] = m_scene->addPath({}, cosmeticPen(measuredStrokeColour(i), 3));
        m_measuredStroke[i]->setZValue(8);
    }
    m_phiMarks = m_scene->addPath({}, cosmeticPen(QColor(0x34, 0x3a, 0x40), 1.2));
    m_phiMarks->setZValue(8);
    m_motor = m_scene->addPath({}, cosmeticPen(kLeverColour, 1.5), QColor(0xf1, 0xf3, 0xf5));
    m_motor->setZValue(9);
    m_exit = m_scene->addEllipse(-3.5, -3.5, 7, 7, cosmeticPen(kTendonColour, 1.5), QBrush(Qt::white));
    m_exit->setFlag(QGraphicsItem::ItemIgnoresTransformations);
    m_exit->setZValue(10);

    // Over the lever and tendon, under the labels and handles: at the optimum the tendon runs
    // along this chord.
    m_optimumChord = m_scene->addPath({}, cosmeticPen(kChordColour, 2.5));
    m_optimumChord->setZValue(9);
    m_optimumChord->setToolTip(tr("At the optimum both tip positions lie on one pulley tangent: the pull is "
                                  "this chord, Δθ_A* = 2·asin(ΔL/2R_A)"));
    m_labelChord = makeLabel(m_scene, tr("chord = ΔL (optimum)"), {6, 4});
    m_labelChord->setBrush(kChordColour.darker(130));

    m_phiLabel = makeLabel(m_scene, {}, {10, 4});
    m_labelOA = makeLabel(m_scene, tr("O_A motor"), {10, 4});
    m_labelOB = makeLabel(m_scene, tr("O_B"), {8, -2});
    m_labelPA = makeLabel(m_scene, tr("P_A"), {-28, -20});
    m_labelPB = makeLabel(m_scene, tr("P_B"), {8, 2});
    m_labelFinger = makeLabel(m_scene, tr("to finger"), {6, -8});

    m_handlePulley = makeHandle(m_scene, tr("Pulley centre: drag to move L and H"));
    m_handleTip = makeHandle(m_scene, tr("Lever tip: drag for R_A and θ_A0 (Shift: R_A only, Ctrl: θ_A0 only)"));
    m_handleRim = makeHandle(m_scene, tr("Pulley rim: drag to change R_B"));

    connect(m_model, &DesignModel::analysisChanged, this, &DesignCanvas::rebuild);
    connect(m_model, &DesignModel::referenceChanged, this, &DesignCanvas::rebuild);
    rebuild();
}

double DesignCanvas::pixelsPerMm() const
{
    return std::abs(transform().m11());
}

void DesignCanvas::rebuild()
{
    const DesignState &state = m_model->state();
    const DesignAnalysis &a = m_model->analysis();
    const Geometry &g = state.document.design.geometry;
    const Pose &start = a.startPose;
    m_warning = a.problem(m_unit);
    const bool bad = !m_warning.isEmpty();
    const QColor lever = bad ? kWarningColour : kLeverColour;
    const QColor tendon = bad ? kWarningColour : kTendonColour;

    const double theta0 = finiteOr(a.thetaA0, kPi / 2);
    const double delta = a.samples.empty() ? 0.0 : finiteOr(a.samples.back().deltaThetaA, 0.0);
    const QPointF origin = toScene({0, 0});
    const double rA = units::toMm(g.rA);

    QPainterPath sector;
    if (delta > 0) {
        sector.moveTo(origin);
        sector.arcTo(QRectF(-rA, -rA, 2 * rA, 2 * rA), degrees(theta0), degrees(delta));
        sector.closeSubpath();
    }
    m_sector->setPath(sector);

    m_leverStart->setPen(cosmeticPen(lever, 4));
    m_leverStart->setLine(QLineF(origin, toScene(start.tip)));
    if (!a.samples.empty()) {
        const Pose &end = a.samples.back().pose;
        m_leverEnd->setLine(QLineF(origin, toScene(end.tip)));
        m_tendonEnd->setPath(tendonPath(g, end, 0));
        m_leverEnd->show();
    } else {
        m_leverEnd->hide();
        m_tendonEnd->setPath({});
    }

    m_pulley->setRect(circleRect(g.pulleyCentre(), g.rB));
    const double stub = std::max(2 * g.rB, 0.012);
    m_tendon->setPen(cosmeticPen(tendon, 2.2));
    m_tendon->setPath(tendonPath(g, start, stub));
    m_exit->setVisible(start.valid);
    m_exit->setPos(toScene(start.exit));
    m_labelPB->setVisible(start.valid);
    m_labelPB->setPos(toScene(start.exit));
    m_labelFinger->setPos(toScene(g.pulleyCentre() + Eigen::Vector2d(g.rB, stub)));
    m_labelFinger->setVisible(start.valid);

    // The closed-form optimum: the chord between its two tip positions (the core's points). It
    // lies on the tendon's tangent, so at the optimum the start tendon continues it to P_B.
    const AnalyticOptimum &optimum = a.sweep.analytic;
    const bool chord = a.valid && optimum.applies;
    QPainterPath chordPath;
    if (chord) {
        chordPath.moveTo(toScene(optimum.tipStart));
        chordPath.lineTo(toScene(optimum.tipEnd));
    }
    m_optimumChord->setPath(chordPath);
    m_optimumChord->setVisible(chord);
    m_labelChord->setVisible(chord);
    if (chord)
        m_labelChord->setPos(toScene(0.5 * (optimum.tipStart + optimum.tipEnd)));

    m_labelOA->setPos(origin);
    m_labelOB->setPos(toScene(g.pulleyCentre()));
    m_labelPA->setPos(toScene(start.tip));

    if (start.valid) {
        const double phi = std::acos(std::clamp(start.cosPhi, -1.0, 1.0));
        m_phiLabel->setText(tr("φ = %1  (cos φ = %2)")
                                .arg(units::angle(phi, AngleUnit::Degrees, 1), units::number(start.cosPhi, 4)));
    } else {
        m_phiLabel->setText(tr("no tangent: tip inside the pulley"));
    }
    m_phiLabel->setBrush(bad ? kWarningColour : QColor(0x34, 0x3a, 0x40));
    m_phiLabel->setPos(toScene(start.tip));

    // Reference design (Compare): a ghost of its start pose.
    QPainterPath ghost;
    if (m_model->hasReference()) {
        const Geometry &rg = m_model->reference().document.design.geometry;
        const Pose &rp = m_model->referenceAnalysis().startPose;
        ghost.moveTo(origin);
        ghost.lineTo(toScene(rp.tip));
        ghost.addEllipse(circleRect(rg.pulleyCentre(), rg.rB));
        ghost.addPath(tendonPath(rg, rp, std::max(2 * rg.rB, 0.012)));
    }
    m_ghost->setPath(ghost);

    m_handlePulley->setPos(toScene(g.pulleyCentre()));
    m_handleTip->setPos(toScene(start.tip));
    m_handleRim->setPos(
        toScene(g.pulleyCentre() + g.rB * Eigen::Vector2d(std::cos(kRimHandleAngle), std::sin(kRimHandleAngle))));

    setPreviewAngle(m_previewAngle);
    setMeasuredAngle(m_measuredAngle);
    setMeasuredStrokes(m_measuredStrokes);
    // An edit that is not a drag (Optimise, undo, a typed value, Open) may move the mechanism
    // out of sight: frame it again then. A drag never reframes under the pointer.
    if (m_drag == Handle::None && !m_panning && !m_model->isContinuingEdit() && viewport()->width() >= 10
        && !mapToScene(viewport()->rect()).boundingRect().contains(mechanismBounds(false)))
        fitToView();
    updateZoomDependent();
    viewport()->update();
}

QString DesignCanvas::optimumChordLabel() const
{
    return m_labelChord->isVisible() ? m_labelChord->text() : QString();
}

void DesignCanvas::setAngleUnit(AngleUnit unit)
{
    m_unit = unit;
    rebuild();
}

void DesignCanvas::setPreviewAngle(std::optional<double> thetaA)
{
    m_previewAngle = thetaA;
    if (!thetaA || !std::isfinite(*thetaA)) {
        m_leverPreview->hide();
        m_tendonPreview->hide();
        return;
    }
    const Geometry &g = m_model->design().geometry;
    const Pose p = evaluatePose(g, *thetaA);
    m_leverPreview->setLine(QLineF(toScene({0, 0}), toScene(p.tip)));
    m_tendonPreview->setPath(tendonPath(g, p, std::max(2 * g.rB, 0.012)));
    m_leverPreview->show();
    m_tendonPreview->show();
}

void DesignCanvas::setCandidate(const std::optional<CanvasCandidate> &candidate)
{
    m_candidate = candidate;
    QPainterPath path;
    if (candidate) {
        const Geometry &g = candidate->geometry;
        const Pose start = evaluatePose(g, candidate->thetaA0);
        const Pose end = evaluatePose(g, candidate->thetaA0 + candidate->deltaThetaA);
        path.moveTo(toScene(end.tip));
        path.lineTo(toScene({0, 0}));
        path.lineTo(toScene(start.tip));
        path.addEllipse(circleRect(g.pulleyCentre(), g.rB));
        if (start.valid)
            path.addPath(tendonPath(g, start, std::max(2 * g.rB, 0.012)));
    }
    m_candidateItem->setPath(path);
    // A candidate with a longer lever or a moved pulley may lie out of sight: frame both then,
    // as an edit that is not a drag does.
    if (candidate && m_drag == Handle::None && !m_panning && viewport()->width() >= 10
        && !mapToScene(viewport()->rect()).boundingRect().contains(mechanismBounds(false)))
        fitToView();
}

void DesignCanvas::setMeasuredAngle(std::optional<double> thetaA)
{
    m_measuredAngle = thetaA;
    const Geometry &g = m_model->design().geometry;
    const Pose p = thetaA && std::isfinite(*thetaA) ? evaluatePose(g, *thetaA) : Pose{};
    if (!p.valid) { // no angle, or the measured tip sits inside this design's pulley
        m_leverMeasured->setVisible(thetaA && std::isfinite(*thetaA));
        m_leverMeasured->setLine(QLineF(toScene({0, 0}), toScene(p.tip)));
        m_tendonMeasured->hide();
        return;
    }
    m_leverMeasured->setLine(QLineF(toScene({0, 0}), toScene(p.tip)));
    m_tendonMeasured->setPath(tendonPath(g, p, std::max(2 * g.rB, 0.012)));
    m_leverMeasured->show();
    m_tendonMeasured->show();
}

void DesignCanvas::setMeasuredStrokes(const std::vector<MeasuredStroke> &strokes)
{
    m_measuredStrokes = strokes;
    for (int i = 0; i < kMaxMeasuredStrokes; ++i) {
        const bool shown = i < int(strokes.size());
        m_measuredStroke[i]->setPath(shown ? measuredSweepPath(m_model->design().geometry, strokes[std::size_t(i)], i) : QPainterPath());
        m_measuredStroke[i]->setToolTip(shown ? tr("Measured stroke: %1").arg(strokes[std::size_t(i)].label) : QString());
        m_measuredStroke[i]->setVisible(shown);
    }
}

/// The motor symbol and the φ marks have a fixed size on screen: rebuilt when zooming.
void DesignCanvas::updateZoomDependent()
{
    const double mmPerPx = 1.0 / std::max(pixelsPerMm(), 1e-9);
    QPainterPath motor;
    const double r = 9 * mmPerPx;
    motor.addEllipse(QPointF(0, 0), r, r);
    motor.moveTo(-1.6 * r, 0);
    motor.lineTo(1.6 * r, 0);
    motor.moveTo(0, -1.6 * r);
    motor.lineTo(0, 1.6 * r);
    m_motor->setPath(motor);

    const Pose &start = m_model->analysis().startPose;
    QPainterPath marks;
    if (start.valid) {
        // φ is between the tip's velocity v̂ and the tendon's pull line û (docs/model.md §2.2, the paper's Eq. 5).
        const QPointF tip = toScene(start.tip);
        const double len = 46 * mmPerPx;
        const Eigen::Vector2d v = leverVelocityDirection(start.thetaA);
        const Eigen::Vector2d pull = start.tip - start.exit;
        const double pullNorm = pull.norm();
        if (pullNorm > 0) {
            const Eigen::Vector2d u = pull / pullNorm;
            marks.moveTo(tip);
            marks.lineTo(tip + QPointF(v.x(), -v.y()) * len);
            marks.moveTo(tip);
            marks.lineTo(tip + QPointF(u.x(), -u.y()) * len);
            const double av = degrees(std::atan2(v.y(), v.x()));
            double sweepDeg = degrees(std::atan2(u.y(), u.x())) - av;
            while (sweepDeg > 180)
                sweepDeg -= 360;
            while (sweepDeg < -180)
                sweepDeg += 360;
            const double ar = 0.7 * len;
            const QRectF arcRect(tip.x() - ar, tip.y() - ar, 2 * ar, 2 * ar);
            marks.arcMoveTo(arcRect, av);
            marks.arcTo(arcRect, av, sweepDeg);
        }
    }
    m_phiMarks->setPath(marks);
}

QRectF DesignCanvas::mechanismBounds(bool withMargin) const
{
    const DesignAnalysis &a = m_model->analysis();
    const Geometry &g = m_model->design().geometry;
    // Points, not QRectF::united: a zero-size rectangle is "null" and would be ignored.
    double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
    const auto add = [&](const QPointF &p) {
        if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
            return;
        x0 = std::min(x0, p.x());
        x1 = std::max(x1, p.x());
        y0 = std::min(y0, p.y());
        y1 = std::max(y1, p.y());
    };
    const auto addCircle = [&](const Eigen::Vector2d &c, double r) {
        const QRectF rect = circleRect(c, r);
        add(rect.topLeft());
        add(rect.bottomRight());
    };
    add(toScene(a.startPose.tip));
    if (!a.samples.empty())
        add(toScene(a.samples.back().pose.tip));
    addCircle(g.pulleyCentre(), g.rB);
    add(toScene(g.pulleyCentre() + Eigen::Vector2d(g.rB, std::max(2 * g.rB, 0.012))));
    if (m_model->hasReference()) {
        const Geometry &rg = m_model->reference().document.design.geometry;
        add(toScene(m_model->referenceAnalysis().startPose.tip));
        addCircle(rg.pulleyCentre(), rg.rB);
    }
    if (m_candidate) {
        const Geometry &cg = m_candidate->geometry;
        add(toScene(evaluatePose(cg, m_candidate->thetaA0).tip));
        add(toScene(evaluatePose(cg, m_candidate->thetaA0 + m_candidate->deltaThetaA).tip));
        addCircle(cg.pulleyCentre(), cg.rB);
    }
    const double margin = withMargin ? std::max(0.08 * std::max(x1 - x0, y1 - y0), 5.0) : 0.0;
    return QRectF(QPointF(x0 - margin, y0 - margin), QPointF(x1 + margin, y1 + margin));
}

void DesignCanvas::fitToView()
{
    const QRectF bounds = mechanismBounds();
    if (!bounds.isValid() || viewport()->width() < 10)
        return;
    fitInView(bounds, Qt::KeepAspectRatio);
    updateZoomDependent();
}

void DesignCanvas::resetView()
{
    m_autoFit = true;
    fitToView();
}

void DesignCanvas::zoomBy(double factor)
{
    zoomAbout(viewport()->rect().center(), factor);
}

void DesignCanvas::zoomAbout(const QPoint &viewportPos, double factor)
{
    const double ppm = pixelsPerMm() * factor;
    if (!(ppm >= 0.05 && ppm <= 2000))
        return;
    m_autoFit = false;
    const QPointF anchor = mapToScene(viewportPos);
    const ViewportAnchor previous = transformationAnchor();
    setTransformationAnchor(QGraphicsView::NoAnchor);
    scale(factor, factor);
    setTransformationAnchor(previous);
    // Scroll so that the scene point under the pointer is under it again.
    const QPoint drift = mapFromScene(anchor) - viewportPos;
    horizontalScrollBar()->setValue(horizontalScrollBar()->value() + drift.x());
    verticalScrollBar()->setValue(verticalScrollBar()->value() + drift.y());
    updateZoomDependent();
}

QPoint DesignCanvas::handleViewPos(Handle h) const
{
    const QGraphicsEllipseItem *item = h == Handle::PulleyCentre ? m_handlePulley
                                       : h == Handle::LeverTip   ? m_handleTip
                                       : h == Handle::PulleyRim  ? m_handleRim
                                                                 : nullptr;
    return item ? mapFromScene(item->pos()) : QPoint();
}

DesignCanvas::Handle DesignCanvas::handleAt(const QPoint &pos) const
{
    Handle best = Handle::None;
    double bestDistance = kHandlePickPx;
    for (Handle h : {Handle::LeverTip, Handle::PulleyRim, Handle::PulleyCentre}) {
        const double d = QLineF(QPointF(pos), QPointF(handleViewPos(h))).length();
        if (d <= bestDistance) {
            bestDistance = d;
            best = h;
        }
    }
    return best;
}

void DesignCanvas::setHover(Handle h)
{
    if (h == m_hover)
        return;
    m_hover = h;
    for (auto [handle, item] : {std::pair{Handle::PulleyCentre, m_handlePulley}, std::pair{Handle::LeverTip, m_handleTip},
                                std::pair{Handle::PulleyRim, m_handleRim}})
        item->setBrush(handle == h ? QBrush(kHandleColour) : QBrush(Qt::white));
    viewport()->setCursor(h == Handle::None ? Qt::ArrowCursor : Qt::OpenHandCursor);
}

void DesignCanvas::mousePressEvent(QMouseEvent *event)
{
    const QPoint pos = event->position().toPoint();
    if (event->button() == Qt::LeftButton) {
        const Handle h = handleAt(pos);
        if (h != Handle::None) {
            m_drag = h;
            m_autoFit = false; // the view must not reframe under the pointer while dragging
            m_mergeDrag = false;
            // Offset in scene units between the handle and the pointer: the design does not jump.
            const QGraphicsItem *item = h == Handle::PulleyCentre ? m_handlePulley
                                        : h == Handle::LeverTip   ? m_handleTip
                                                                  : m_handleRim;
            m_grabOffset = item->pos() - mapToScene(pos);
            viewport()->setCursor(Qt::ClosedHandCursor);
            event->accept();
            return;
        }
    }
    if (event->button() == Qt::LeftButton || event->button() == Qt::MiddleButton) {
        m_panning = true;
        m_lastPanPos = pos;
        viewport()->setCursor(Qt::SizeAllCursor);
        event->accept();
        return;
    }
    QGraphicsView::mousePressEvent(event);
}

void DesignCanvas::mouseMoveEvent(QMouseEvent *event)
{
    const QPoint pos = event->position().toPoint();
    m_pointer = pos;
    const Eigen::Vector2d p = fromScene(mapToScene(pos));
    Q_EMIT pointerMoved(p.x(), p.y());
    if (m_drag != Handle::None) {
        dragTo(mapToScene(pos) + m_grabOffset, event->modifiers());
        event->accept();
        return;
    }
    if (m_panning) {
        const QPoint d = pos - m_lastPanPos;
        m_lastPanPos = pos;
        m_autoFit = false;
        horizontalScrollBar()->setValue(horizontalScrollBar()->value() - d.x());
        verticalScrollBar()->setValue(verticalScrollBar()->value() - d.y());
        event->accept();
        return;
    }
    setHover(handleAt(pos));
    viewport()->update(); // hover readout follows the pointer
    QGraphicsView::mouseMoveEvent(event);
}

void DesignCanvas::mouseReleaseEvent(QMouseEvent *event)
{
    if (m_drag != Handle::None) {
        dragTo(mapToScene(event->position().toPoint()) + m_grabOffset, event->modifiers());
        m_drag = Handle::None;
        m_hover = Handle::None;
        m_model->finishEdit();
        setHover(handleAt(event->position().toPoint()));
        event->accept();
        return;
    }
    if (m_panning) {
        m_panning = false;
        viewport()->setCursor(Qt::ArrowCursor);
        event->accept();
        return;
    }
    QGraphicsView::mouseReleaseEvent(event);
}

void DesignCanvas::dragTo(const QPointF &scenePos, Qt::KeyboardModifiers modifiers)
{
    const Eigen::Vector2d p = fromScene(scenePos);
    if (!p.allFinite())
        return;
    DesignState next = m_model->state();
    Geometry &g = next.document.design.geometry;
    QString text;
    int id = DesignModel::EditNone;
    switch (m_drag) {
    case Handle::PulleyCentre:
        g.l = std::clamp(p.x(), -DesignLimits::maxLength, DesignLimits::maxLength);
        g.h = std::clamp(p.y(), -DesignLimits::maxLength, DesignLimits::maxLength);
        text = tr("Move pulley");
        id = DesignModel::EditPulleyCentre;
        break;
    case Handle::LeverTip: {
        const bool radiusOnly = modifiers.testFlag(Qt::ShiftModifier);
        const bool angleOnly = modifiers.testFlag(Qt::ControlModifier) && !radiusOnly;
        if (!angleOnly)
            g.rA = std::clamp(p.norm(), kMinLength, DesignLimits::maxLength);
        if (!radiusOnly && p.norm() > 0) {
            // Keep the angle continuous with the current start angle (no 2π jumps).
            const double current = m_model->analysis().thetaA0;
            double theta = std::atan2(p.y(), p.x());
            theta += 2 * kPi * std::round((current - theta) / (2 * kPi));
            next.document.thetaA0 = theta;
        }
        text = radiusOnly ? tr("Change R_A") : angleOnly ? tr("Change start angle") : tr("Move lever tip");
        id = DesignModel::EditLeverTip;
        break;
    }
    case Handle::PulleyRim:
        g.rB = std::clamp((p - g.pulleyCentre()).norm(), kMinLength, DesignLimits::maxLength);
        text = tr("Change R_B");
        id = DesignModel::EditPulleyRim;
        break;
    case Handle::None:
        return;
    }
    m_model->apply(next, text, id, std::exchange(m_mergeDrag, true));
}

void DesignCanvas::wheelEvent(QWheelEvent *event)
{
    const double steps = event->angleDelta().y() / 120.0;
    if (steps != 0)
        zoomAbout(event->position().toPoint(), std::pow(1.2, steps));
    event->accept();
}

void DesignCanvas::resizeEvent(QResizeEvent *event)
{
    QGraphicsView::resizeEvent(event);
    if (m_autoFit)
        fitToView();
}

void DesignCanvas::leaveEvent(QEvent *event)
{
    m_pointer = {-1, -1};
    setHover(Handle::None);
    Q_EMIT pointerLeft();
    viewport()->update();
    QGraphicsView::leaveEvent(event);
}

void DesignCanvas::drawBackground(QPainter *painter, const QRectF &rect)
{
    painter->fillRect(rect, Qt::white);
    painter->setRenderHint(QPainter::Antialiasing, false); // crisp and cheap: ~150 lines per frame
    const double ppm = pixelsPerMm();
    if (ppm <= 0)
        return;
    static constexpr double kSteps[] = {0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000};
    double minor = kSteps[std::size(kSteps) - 1];
    for (double s : kSteps) {
        if (s * ppm >= 9) {
            minor = s;
            break;
        }
    }
    const double major = minor * ((minor == 2 || minor == 0.2 || minor == 20 || minor == 200) ? 5 : 10);
    // One drawLines() call per colour: a call per line cost more than drawing it.
    QVarLengthArray<QLineF, 256> lines;
    const auto drawLines = [&](double spacing, const QColor &colour) {
        painter->setPen(cosmeticPen(colour, 1));
        lines.clear();
        const double x0 = std::floor(rect.left() / spacing) * spacing;
        for (double x = x0; x <= rect.right(); x += spacing)
            lines.append(QLineF(x, rect.top(), x, rect.bottom()));
        const double y0 = std::floor(rect.top() / spacing) * spacing;
        for (double y = y0; y <= rect.bottom(); y += spacing)
            lines.append(QLineF(rect.left(), y, rect.right(), y));
        painter->drawLines(lines.constData(), int(lines.size()));
    };
    drawLines(minor, QColor(0xf1, 0xf3, 0xf5));
    drawLines(major, QColor(0xdc, 0xe0, 0xe4));
    painter->setPen(cosmeticPen(QColor(0xad, 0xb5, 0xbd), 1));
    painter->drawLine(QPointF(rect.left(), 0), QPointF(rect.right(), 0));
    painter->drawLine(QPointF(0, rect.top()), QPointF(0, rect.bottom()));
}

void DesignCanvas::drawForeground(QPainter *painter, const QRectF &rect)
{
    Q_UNUSED(rect);
    painter->save();
    // Viewport coordinates from here on, on screen and in an export drawn at another scale
    // (resetTransform() would put a 2× PNG's labels at their 1× positions).
    painter->setWorldTransform(viewportTransform().inverted() * painter->worldTransform());
    const QRect area = viewport()->rect();
    QFont small = font();
    small.setPointSizeF(small.pointSizeF() * 0.85);
    painter->setFont(small);

    // mm labels of the major grid lines along the bottom and the left edge.
    const double ppm = pixelsPerMm();
    if (ppm > 0) {
        static constexpr double kLabelSteps[] = {1, 2, 5, 10, 20, 50, 100, 200, 500, 1000};
        double step = 1000;
        for (double s : kLabelSteps) {
            if (s * ppm >= 60) {
                step = s;
                break;
            }
        }
        const QPointF topLeft = mapToScene(area.topLeft());
        const QPointF bottomRight = mapToScene(area.bottomRight());
        painter->setPen(QColor(0x86, 0x8e, 0x96));
        const int decimals = step < 1 ? 1 : 0;
        const int ascent = painter->fontMetrics().ascent();
        for (double x = std::ceil(topLeft.x() / step) * step; x <= bottomRight.x(); x += step) {
            const int vx = mapFromScene(QPointF(x, 0)).x();
            painter->drawStaticText(QPointF(vx + 3, area.bottom() - 4 - ascent), gridLabel(x, decimals));
        }
        for (double y = std::ceil(topLeft.y() / step) * step; y <= bottomRight.y(); y += step) {
            const int vy = mapFromScene(QPointF(0, y)).y();
            painter->drawStaticText(QPointF(4, vy - 3 - ascent), gridLabel(-y, decimals));
        }
        const QStaticText &unit = gridLabel(std::numeric_limits<double>::quiet_NaN(), 0);
        painter->drawStaticText(QPointF(area.right() - 6 - unit.size().width(), area.top() + 4), unit);
    }

    painter->setFont(font());
    if (!m_warning.isEmpty()) {
        const QRect box = warningRect();
        painter->setPen(Qt::NoPen);
        painter->setBrush(QColor(0xff, 0xf4, 0xe6, 235));
        painter->drawRoundedRect(box.adjusted(-6, -4, 6, 4), 4, 4);
        painter->setPen(kWarningColour.darker(120));
        painter->drawText(box, Qt::TextWordWrap | Qt::AlignLeft, m_warning);
    }

    const Handle readoutFor = m_drag != Handle::None ? m_drag : m_hover;
    if (readoutFor != Handle::None && area.contains(m_pointer)) {
        const QString text = handleReadout(readoutFor);
        QRect box = painter->fontMetrics().boundingRect(QRect(0, 0, 400, 100), Qt::AlignLeft, text);
        box.moveTopLeft(m_pointer + QPoint(16, 14));
        if (box.right() > area.right() - 4)
            box.moveRight(m_pointer.x() - 12);
        if (box.bottom() > area.bottom() - 4)
            box.moveBottom(m_pointer.y() - 12);
        painter->setPen(QColor(0xce, 0xd4, 0xda));
        painter->setBrush(QColor(0xff, 0xff, 0xff, 240));
        painter->drawRoundedRect(box.adjusted(-5, -3, 5, 3), 3, 3);
        painter->setPen(QColor(0x21, 0x25, 0x29));
        painter->drawText(box, Qt::AlignLeft, text);
    }
    painter->restore();
}

QRect DesignCanvas::warningRect() const
{
    if (m_warning.isEmpty())
        return {};
    // At most 40 % of the width, in the corner that covers least of the pulley and the lever.
    const QRect area = viewport()->rect().adjusted(10, 10, -10, -10);
    const QFontMetrics fm(font());
    const int width = std::max(160, std::min(area.width() * 2 / 5, 420));
    QRect box = fm.boundingRect(QRect(0, 0, width, area.height()), Qt::TextWordWrap | Qt::AlignLeft, m_warning);
    const Geometry &g = m_model->design().geometry;
    const QRect pulley = mapFromScene(circleRect(g.pulleyCentre(), g.rB)).boundingRect();
    const QRect lever = QRect(mapFromScene(QPointF(0, 0)), mapFromScene(toScene(m_model->analysis().startPose.tip)))
                            .normalized();
    const auto covered = [&](const QRect &r) {
        const auto size = [](const QRect &x) { return x.isValid() ? qint64(x.width()) * x.height() : 0; };
        return 4 * size(r.intersected(pulley.adjusted(-6, -6, 6, 6))) + size(r.intersected(lever));
    };
    const int bottomY = area.bottom() - box.height() - QFontMetrics(font()).height() - 8; // above the mm labels
    const QPoint corners[] = {area.topLeft(), QPoint(area.right() - box.width(), area.top()),
                              QPoint(area.left() + 40, bottomY), QPoint(area.right() - box.width(), bottomY)};
    QRect best;
    qint64 bestCovered = -1;
    for (const QPoint &c : corners) {
        const QRect r(c, box.size());
        const qint64 k = covered(r.adjusted(-6, -4, 6, 4));
        if (bestCovered < 0 || k < bestCovered) {
            best = r;
            bestCovered = k;
        }
    }
    return best;
}

const QStaticText &DesignCanvas::gridLabel(double value, int decimals)
{
    // Grid labels repeat from frame to frame: laid out once, kept (bounded, cleared when full).
    const QString text = std::isnan(value) ? tr("grid: mm") : units::number(value == 0 ? 0.0 : value, decimals);
    auto it = m_gridLabels.find(text);
    if (it == m_gridLabels.end()) {
        if (m_gridLabels.size() > 512)
            m_gridLabels.clear();
        QStaticText label(text);
        label.setTextFormat(Qt::PlainText);
        label.setPerformanceHint(QStaticText::AggressiveCaching);
        it = m_gridLabels.insert(text, label);
    }
    return it.value();
}

QString DesignCanvas::handleReadout(Handle h) const
{
    const Geometry &g = m_model->design().geometry;
    switch (h) {
    case Handle::PulleyCentre:
        // At the optimum, cos φ0, Δθ_A and J depend on R_A only: moving the pulley moves where
        // the stroke lies, which the read-out says, instead of numbers that seem stuck.
        if (!m_model->state().document.thetaA0 && m_model->analysis().valid && m_model->analysis().sweep.feasible())
            return tr("L = %1\nH = %2\noptimal θ_A0 = %3\n(at the optimum cos φ0, Δθ_A and J depend on R_A only)")
                .arg(units::mm(g.l, 2), units::mm(g.h, 2), units::angle(m_model->analysis().thetaA0, m_unit));
        return tr("L = %1\nH = %2").arg(units::mm(g.l, 2), units::mm(g.h, 2));
    case Handle::LeverTip:
        return tr("R_A = %1\nθ_A0 = %2").arg(units::mm(g.rA, 2), units::angle(m_model->analysis().thetaA0, m_unit));
    case Handle::PulleyRim:
        return tr("R_B = %1").arg(units::mm(g.rB, 2));
    case Handle::None:
        break;
    }
    return {};
}

bool DesignCanvas::exportPng(const QString &path, QString *error)
{
    QImage image(viewport()->size() * 2, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    {
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        render(&painter, QRectF(image.rect()), viewport()->rect());
    }
    if (!image.save(path, "PNG")) {
        if (error)
            *error = tr("Cannot write %1.").arg(path);
        return false;
    }
    return true;
}

bool DesignCanvas::exportSvg(const QString &path, QString *error)
{
    // True scale: user units are millimetres and the file's width and height say so, so that
    // it prints and imports into CAD at 1 mm = 1 mm. Items fixed in size on screen (labels,
    // the exit point) come out at their screen size at 96 dpi; the drag handles are left out.
    constexpr double kPxPerMm = 96 / 25.4;
    const QRectF bounds = mechanismBounds(true);
    const QSize px(int(std::ceil(bounds.width() * kPxPerMm)), int(std::ceil(bounds.height() * kPxPerMm)));
    const QRectF box(bounds.topLeft(), QSizeF(px.width() / kPxPerMm, px.height() / kPxPerMm));
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        if (error)
            *error = tr("Cannot write %1: %2").arg(path, file.errorString());
        return false;
    }
    QSvgGenerator generator;
    generator.setOutputDevice(&file);
    generator.setResolution(96);
    generator.setSize(px);
    generator.setViewBox(box);
    generator.setTitle(tr("Dextra design"));
    generator.setDescription(tr("Millimetres, true scale; y up is drawn up."));
    QPainter painter;
    if (!painter.begin(&generator)) {
        file.cancelWriting();
        if (error)
            *error = tr("Cannot write %1.").arg(path);
        return false;
    }
    QGraphicsEllipseItem *const handles[] = {m_handlePulley, m_handleTip, m_handleRim};
    for (QGraphicsEllipseItem *h : handles)
        h->hide();
    painter.fillRect(box, Qt::white);
    // 1 painter unit = 1 px so that fixed-size items keep their screen size; the scene (mm) is
    // scaled into it and back, which leaves the mechanism in millimetres.
    painter.translate(box.topLeft());
    painter.scale(1 / kPxPerMm, 1 / kPxPerMm);
    m_scene->render(&painter, QRectF(QPointF(0, 0), QSizeF(px)), box, Qt::IgnoreAspectRatio);
    painter.end();
    for (QGraphicsEllipseItem *h : handles)
        h->show();
    if (!file.commit()) {
        if (error)
            *error = tr("Cannot write %1: %2").arg(path, file.errorString());
        return false;
    }
    return true;
}

} // namespace dextra
