// SPDX-License-Identifier: GPL-3.0-or-later
#include "design/partsexport.h"
#include "design/designmodel.h"
#include "design/designworkspace.h"

#include "dextra/formats/file.h"
#include "dextra/design/designfile.h"
#include "dextra/design/provenance.h"
#include "dextra/fabrication/drawings.h"
#include "dextra/fabrication/scad.h"
#include "dextra/interop/lerobot.h"
#include "dextra/interop/mjcf.h"
#include "dextra/interop/urdf.h"

#include <QFileInfo>
#include <QMenu>
#include <QPainter>
#include <QPainterPath>
#include <QProgressDialog>
#include <QVBoxLayout>

namespace dextra {

using namespace fabrication;

PartsPreview::PartsPreview(QWidget *parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("partsPreview"));
    setMinimumSize(240, 200);
}

void PartsPreview::setParts(const Result<Parts> &parts)
{
    if (parts) {
        m_parts = parts.value();
        m_problem.clear();
    } else {
        m_parts.reset();
        m_problem = parts.errorString();
    }
    update();
}

void PartsPreview::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), palette().base());
    p.setRenderHint(QPainter::Antialiasing);
    if (!m_parts) {
        p.setPen(QColor(200, 90, 0));
        p.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap, m_problem);
        return;
    }
    // Plate where it is, the lever beside it: the layout of the DXF, SVG and STL.
    struct Shape
    {
        std::vector<Point> outline;
        std::vector<Circle> holes, marks;
    };
    std::vector<Shape> shapes;
    for (const Part *part : {&m_parts->plate, &m_parts->lever}) {
        const double dx = part == &m_parts->lever ? m_parts->leverLayoutX : 0;
        Shape s;
        for (Point q : sampledOutline(part->outline))
            s.outline.push_back({q.x + dx, q.y});
        for (Circle c : part->holes)
            s.holes.push_back({{c.centre.x + dx, c.centre.y}, c.radius});
        s.marks = part->marks;
        shapes.push_back(std::move(s));
    }
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const Shape &s : shapes)
        for (Point q : s.outline) {
            x0 = std::min(x0, q.x), x1 = std::max(x1, q.x);
            y0 = std::min(y0, q.y), y1 = std::max(y1, q.y);
        }
    const double margin = 16;
    const double scale = std::min((width() - 2 * margin) / (x1 - x0), (height() - 2 * margin) / (y1 - y0));
    const auto map = [&](Point q) {
        return QPointF(margin + (q.x - x0) * scale, height() - margin - (q.y - y0) * scale);
    };
    for (const Shape &s : shapes) {
        QPainterPath path;
        path.setFillRule(Qt::OddEvenFill);
        QPolygonF polygon;
        for (Point q : s.outline)
            polygon << map(q);
        path.addPolygon(polygon);
        path.closeSubpath();
        for (const Circle &c : s.holes)
            path.addEllipse(map(c.centre), c.radius * scale, c.radius * scale);
        p.setPen(QPen(QColor(200, 0, 0), 1.2));
        p.setBrush(QColor(255, 220, 200));
        p.drawPath(path);
        p.setPen(QPen(QColor(0, 0, 200), 1, Qt::DashLine));
        p.setBrush(Qt::NoBrush);
        for (const Circle &c : s.marks)
            p.drawEllipse(map(c.centre), c.radius * scale, c.radius * scale);
    }
    p.setPen(palette().text().color());
    p.drawText(QRectF(8, 4, width() - 16, 20), Qt::AlignLeft,
               tr("Plate with pulley guide and lever, %1 mm wide").arg(x1 - x0, 0, 'f', 1));
}

PartsExport::PartsExport(DesignWorkspace *workspace, QWidget *window, MessageSink showError, SavePathQuestion askPath)
    : QObject(workspace), m_workspace(workspace), m_window(window), m_showError(std::move(showError)),
      m_askPath(std::move(askPath))
{
    m_stl.onFinished([this](const Result<QByteArray> &stl) {
        if (m_progress) {
            m_progress->hide();
            m_progress->deleteLater();
            m_progress = nullptr;
        }
        Status written = stl ? writeFileAtomically(m_stlPath, stl.value()) : Status(Error{stl.errorString()});
        if (!written) {
            m_showError(tr("Export failed"), written.errorString());
            Q_EMIT stlFinished(false, written.errorString());
            return;
        }
        Q_EMIT stlFinished(true, tr("Exported %1").arg(QFileInfo(m_stlPath).fileName()));
    });
    connect(workspace->model(), &DesignModel::stateChanged, this, [this] {
        if (m_preview)
            m_preview->setParts(currentParts());
    });
}

Result<Parts> PartsExport::currentParts() const
{
    return makeParts(m_workspace->model()->design().geometry, m_options);
}

Provenance PartsExport::provenance() const
{
    return provenanceFor(m_workspace->documentToSave(), QFileInfo(m_workspace->documentName()).completeBaseName());
}

void PartsExport::addActions(QMenu *menu)
{
    menu->addSeparator();
    const auto add = [this, menu](const QString &text, const char *format, const QString &title, const QString &filter) {
        QAction *a = menu->addAction(text, this, [this, format, title, filter] {
            interactive(QLatin1String(format), title, filter);
        });
        a->setObjectName(QStringLiteral("export-") + QLatin1String(format));
    };
    add(tr("Parts as OpenSCAD…"), "scad", tr("Export parts"), tr("OpenSCAD (*.scad)"));
    add(tr("Parts as STL…"), "stl", tr("Export parts"), tr("STL (*.stl)"));
    add(tr("Parts as DXF…"), "dxf", tr("Export parts"), tr("DXF (*.dxf)"));
    add(tr("Parts as SVG (true scale)…"), "svg-parts", tr("Export parts"), tr("SVG image (*.svg)"));
    QAction *preview = menu->addAction(tr("Parts preview…"), this, [this] { showPreview(); });
    preview->setObjectName(QStringLiteral("partsPreviewAction"));
    menu->addSeparator();
    add(tr("MuJoCo model (MJCF)…"), "mjcf", tr("Export MuJoCo model"), tr("MJCF (*.xml)"));
    add(tr("URDF robot model…"), "urdf", tr("Export URDF"), tr("URDF (*.urdf)"));
    add(tr("ros2_control fragment…"), "ros2-control", tr("Export ros2_control"), tr("xacro (*.xacro)"));
    add(tr("LeRobot calibration…"), "lerobot", tr("Export LeRobot calibration"), tr("JSON (*.json)"));
}

void PartsExport::interactive(const QString &format, const QString &title, const QString &filter)
{
    const QString path = m_askPath(title, filter);
    if (path.isEmpty())
        return;
    if (format == QLatin1String("stl"))
        exportStl(path);
    else
        exportFile(format, path);
}

bool PartsExport::exportFile(const QString &format, const QString &path)
{
    const DesignDocument doc = m_workspace->documentToSave();
    const Provenance prov = provenance();
    Result<QByteArray> bytes = Error{tr("unknown format %1").arg(format)};
    const bool parts = format == QLatin1String("scad") || format == QLatin1String("dxf") || format == QLatin1String("svg-parts");
    if (parts) {
        const Result<Parts> made = currentParts();
        if (!made) {
            bytes = Error{made.errorString()};
        } else if (format == QLatin1String("scad")) {
            bytes = scadSource(doc.design.geometry, m_options, prov);
        } else if (format == QLatin1String("dxf")) {
            bytes = dxfParts(made.value(), prov);
        } else {
            bytes = svgParts(made.value(), prov);
        }
    } else if (format == QLatin1String("mjcf")) {
        const DesignAnalysis &a = m_workspace->model()->analysis();
        if (!a.valid || !a.stroke.feasible)
            bytes = Error{tr("No feasible stroke to export: %1").arg(a.problem())};
        else
            bytes = interop::mjcfModel(doc, a.stroke, prov);
    } else if (format == QLatin1String("urdf")) {
        bytes = interop::urdfModel(doc, prov);
    } else if (format == QLatin1String("ros2-control")) {
        bytes = interop::ros2ControlFragment(doc, prov);
    } else if (format == QLatin1String("lerobot")) {
        bytes = interop::leRobotCalibration(doc);
    }
    Status written = bytes ? writeFileAtomically(path, bytes.value()) : Status(Error{bytes.errorString()});
    if (!written) {
        m_showError(tr("Export failed"), written.errorString());
        return false;
    }
    return true;
}

bool PartsExport::exportStl(const QString &path)
{
    if (stlRunning())
        return false;
    const Result<Parts> made = currentParts();
    if (!made) {
        m_showError(tr("Export failed"), made.errorString());
        return false;
    }
    const Provenance prov = provenance();
    const QByteArray scad = scadSource(m_workspace->model()->design().geometry, m_options, prov);
    m_stlPath = path;
    m_stl.start([scad, prov, program = m_openScad](auto &run) {
        OpenScadRun openScad;
        openScad.program = program;
        openScad.cancelled = [&run] { return run.isCancelled(); };
        return renderStl(scad, prov, openScad);
    });
    m_progress = new QProgressDialog(tr("Rendering the parts with OpenSCAD…"), tr("Cancel"), 0, 0, m_window);
    m_progress->setObjectName(QStringLiteral("stlProgress"));
    m_progress->setWindowTitle(tr("Export parts"));
    m_progress->setMinimumDuration(300);
    connect(m_progress, &QProgressDialog::canceled, this, [this] { m_stl.cancel(); });
    return true;
}

PartsPreview *PartsExport::showPreview()
{
    if (!m_previewDialog) {
        m_previewDialog = new QDialog(m_window);
        m_previewDialog->setObjectName(QStringLiteral("partsPreviewDialog"));
        m_previewDialog->setWindowTitle(tr("Parts preview"));
        m_preview = new PartsPreview(m_previewDialog);
        auto *layout = new QVBoxLayout(m_previewDialog);
        layout->addWidget(m_preview);
    }
    m_preview->setParts(currentParts());
    m_previewDialog->show();
    m_previewDialog->raise();
    return m_preview;
}

} // namespace dextra
