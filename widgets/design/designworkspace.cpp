// SPDX-License-Identifier: GPL-3.0-or-later
#include "design/designworkspace.h"

#include "common/settings.h"
#include "common/plotwidget.h"
#include "common/readouthost.h"
#include "design/analysisplots.h"
#include "design/tensionplot.h"
#include "design/comparepanel.h"
#include "design/designcanvas.h"
#include "design/designmapview.h"
#include "design/designmodel.h"
#include "design/optimizedialog.h"
#include "design/paretoview.h"
#include "design/parameterpanel.h"
#include "design/partsexport.h"
#include "design/strokepreview.h"
#include "design/tolerancepanel.h"

#include "dextra/formats/file.h"
#include "dextra/design/exports.h"

#include <QAction>
#include <QActionGroup>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QJsonObject>
#include <QLabel>
#include <QListWidget>
#include <QMainWindow>
#include <QMenuBar>
#include <QPainter>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QStatusBar>
#include <QStyle>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>
#include <QVBoxLayout>

namespace dextra {

namespace {

const QString kDefaultDesign = QStringLiteral(":/designs/table3.json");

QString designFilter()
{
    return DesignWorkspace::tr("Dextra designs (*.json);;All files (*)");
}

} // namespace

DesignWorkspace::DesignWorkspace(QMainWindow *window)
    : QObject(window)
    , m_window(window)
    , m_model(new DesignModel(this))
    , m_canvas(new DesignCanvas(m_model, window))
    , m_panel(new ParameterPanel(m_model, window))
    , m_plots(new AnalysisPlots(m_model, window))
    , m_tension(new TensionPlot(m_model, window))
    , m_preview(new StrokePreview(m_model, window))
    , m_compare(new ComparePanel(m_model, window))
    , m_designMap(new DesignMapView(m_model, window))
    , m_tolerance(new TolerancePanel(m_model, window))
    , m_history(new QListWidget(window))
    , m_pointerLabel(new QLabel(window))
    , m_cosPhiLabel(new QLabel(window))
    , m_strokeLabel(new QLabel(window))
    , m_costLabel(new QLabel(window))
    , m_problemLabel(new QLabel(window))
{
    setObjectName(QStringLiteral("designWorkspace"));
    createDocks();

    m_pointerLabel->setObjectName(QStringLiteral("pointerLabel"));
    m_cosPhiLabel->setObjectName(QStringLiteral("cosPhiLabel"));
    m_strokeLabel->setObjectName(QStringLiteral("strokeLabel"));
    m_costLabel->setObjectName(QStringLiteral("costLabel"));
    // The read-outs change on every mouse move: hosted, they repaint alone instead of laying
    // out and repainting the whole status bar and the main window each time.
    for (QLabel *l : {m_pointerLabel, m_cosPhiLabel, m_strokeLabel, m_costLabel}) {
        l->setMinimumWidth(l == m_pointerLabel ? 200 : 120);
        m_window->statusBar()->addPermanentWidget(new ReadoutHost(l, m_window));
    }
    // Why the stroke is infeasible: in the stretching part of the status bar, cut with "…" to
    // the room left of the read-outs (the whole sentence is in the tool tip and on the canvas).
    m_problemLabel->setObjectName(QStringLiteral("statusProblemLabel"));
    m_problemLabel->setMinimumWidth(0);
    m_problemLabel->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    m_statusBar = m_window->statusBar();
    m_window->statusBar()->addWidget(m_problemLabel, 1);
    m_window->statusBar()->installEventFilter(this);

    connect(m_canvas, &DesignCanvas::pointerMoved, this, [this](double x, double y) {
        m_pointerLabel->setText(tr("x %1  y %2").arg(units::mm(x, 1), units::mm(y, 1)));
    });
    connect(m_canvas, &DesignCanvas::pointerLeft, this, [this] { m_pointerLabel->setText(QString()); });
    connect(m_preview, &StrokePreview::previewAngleChanged, m_canvas, &DesignCanvas::setPreviewAngle);
    connect(m_model, &DesignModel::analysisChanged, this, &DesignWorkspace::updateStatus);
    connect(m_model, &DesignModel::modifiedChanged, this, &DesignWorkspace::documentNameChanged);
    connect(m_model, &DesignModel::filePathChanged, this, &DesignWorkspace::documentNameChanged);
    connect(m_model->undoStack(), &QUndoStack::indexChanged, this, &DesignWorkspace::documentNameChanged);

    m_messageSink = [this](const QString &title, const QString &text) {
        QMessageBox::warning(m_window, title, text);
    };
    m_saveQuestion = [this](const QString &text) {
        return QMessageBox::question(m_window, tr("Unsaved changes"), text,
                                     QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel,
                                     QMessageBox::Save);
    };
    m_savePathQuestion = [this](const QString &title, const QString &filter) {
        return QFileDialog::getSaveFileName(m_window, title, settings::value(settings::kLastFolder).toString(),
                                            filter);
    };
    updateStatus();
}

DesignWorkspace::~DesignWorkspace() = default;

QWidget *DesignWorkspace::page() const
{
    return m_canvas;
}

void DesignWorkspace::createDocks()
{
    const auto makeDock = [this](const QString &title, const QString &name, QWidget *content,
                                 Qt::DockWidgetArea area) {
        auto *dock = new QDockWidget(title, m_window);
        dock->setObjectName(name); // saveState()/restoreState() need it
        dock->setWidget(content);
        m_window->addDockWidget(area, dock);
        m_docks.push_back(dock);
        return dock;
    };
    m_preview->addSideWidget(m_panel->resultBox());
    auto *scroll = new QScrollArea(m_window);
    scroll->setWidget(m_panel);
    scroll->setWidgetResizable(true);
    scroll->setMinimumWidth(m_panel->sizeHint().width() + 24);
    QDockWidget *parameters = makeDock(tr("Parameters"), QStringLiteral("parametersDock"), scroll, Qt::LeftDockWidgetArea);
    QDockWidget *plots = makeDock(tr("Plots"), QStringLiteral("plotsDock"), m_plots, Qt::RightDockWidgetArea);
    QDockWidget *preview = makeDock(tr("Stroke"), QStringLiteral("previewDock"), m_preview,
                                    Qt::BottomDockWidgetArea);

    m_history->setObjectName(QStringLiteral("historyList"));
    auto *historyBox = new QWidget(m_window);
    auto *historyLayout = new QVBoxLayout(historyBox);
    historyLayout->setContentsMargins(4, 4, 4, 4);
    historyLayout->addWidget(m_history, 1);
    auto *apply = new QPushButton(tr("Apply selected result"), historyBox);
    apply->setObjectName(QStringLiteral("historyApply"));
    historyLayout->addWidget(apply);
    const auto applySelected = [this] {
        const int row = m_history->currentRow();
        if (row >= 0 && row < int(m_results.size()))
            applyOptimization(m_results[size_t(row)]);
    };
    connect(apply, &QPushButton::clicked, this, applySelected);
    connect(m_history, &QListWidget::itemDoubleClicked, this, applySelected);
    QDockWidget *history = makeDock(tr("Optimisation results"), QStringLiteral("historyDock"), historyBox,
                                    Qt::BottomDockWidgetArea);
    QDockWidget *compare = makeDock(tr("Compare"), QStringLiteral("compareDock"), m_compare, Qt::BottomDockWidgetArea);
    m_window->splitDockWidget(preview, compare, Qt::Horizontal);
    m_window->tabifyDockWidget(compare, history);
    QDockWidget *tension = makeDock(tr("Tension"), QStringLiteral("tensionDock"), m_tension, Qt::BottomDockWidgetArea);
    m_window->tabifyDockWidget(compare, tension);
    QDockWidget *tolerance = makeDock(tr("Tolerances"), QStringLiteral("toleranceDock"), m_tolerance,
                                      Qt::BottomDockWidgetArea);
    m_window->tabifyDockWidget(compare, tolerance);
    compare->raise();
    // The map beside the plots, behind them at first: it computes only while shown.
    QDockWidget *map = makeDock(tr("Design map"), QStringLiteral("designMapDock"), m_designMap, Qt::RightDockWidgetArea);
    // A tabbed dock is "shown" also behind another tab (visibilityChanged(true) on show), so the
    // map asks, once the layout has settled, whether any of it can be seen.
    connect(map, &QDockWidget::visibilityChanged, m_designMap, [this, map] {
        QTimer::singleShot(0, m_designMap, [this, map] {
            m_designMap->setActive(map->isVisible() && !m_designMap->visibleRegion().isEmpty());
        });
    });
    // Plots first in the tab bar: a window restored with the docks hidden (closed on another
    // workspace) shows the first tab in front.
    m_window->tabifyDockWidget(plots, map);
    plots->raise();
    // The window shows a workspace's docks in this order; of tabbed docks that were never shown
    // (the window opened on another workspace) the first shown is in front: the plots before the
    // map, Compare before the others below the canvas. MainWindow keeps what a user raised.
    m_docks = {parameters, plots, map, preview, compare, tension, tolerance, history};
    connect(m_tolerance, &TolerancePanel::bandChanged, this, [this] {
        const auto &band = m_tolerance->band();
        m_plots->setToleranceBand(band ? std::optional<CosPhiBand>(band->band) : std::nullopt);
    });
    m_window->resizeDocks({preview}, {235}, Qt::Vertical);
    m_window->resizeDocks({preview, compare}, {700, 560}, Qt::Horizontal);
}

void DesignWorkspace::fitDocks(int windowWidth)
{
    // Parameters at the width its fields need, the canvas at least a third, the plots the rest.
    QDockWidget *parameters = m_docks.at(0);
    QDockWidget *plots = m_docks.at(1); // see createDocks()
    const int parametersWidth = parameters->widget()->minimumWidth();
    const int plotsWidth = std::max(300, std::min(520, (windowWidth - parametersWidth) / 2));
    m_window->resizeDocks({parameters, plots}, {parametersWidth, plotsWidth}, Qt::Horizontal);
}

void DesignWorkspace::createActions(QMenu *file, QMenu *view, QToolBar *toolBar)
{
    QUndoStack *undo = m_model->undoStack();
    QStyle *st = m_window->style();

    QAction *newAction = file->addAction(st->standardIcon(QStyle::SP_FileIcon), tr("&New"), this,
                                         &DesignWorkspace::newDocument);
    newAction->setShortcut(QKeySequence::New);
    newAction->setToolTip(tr("New design (the built hand, Table III)"));
    QAction *openAction = file->addAction(st->standardIcon(QStyle::SP_DialogOpenButton), tr("&Open…"), this,
                                          &DesignWorkspace::openFileInteractive);
    openAction->setShortcut(QKeySequence::Open);
    m_recentMenu = file->addMenu(tr("Open &Recent"));
    QAction *saveAction = file->addAction(st->standardIcon(QStyle::SP_DialogSaveButton), tr("&Save"), this,
                                          &DesignWorkspace::save);
    saveAction->setShortcut(QKeySequence::Save);
    QAction *saveAsAction = file->addAction(tr("Save &As…"), this, &DesignWorkspace::saveAs);
    saveAsAction->setShortcut(QKeySequence::SaveAs);
    file->addSeparator();
    QMenu *exportMenu = file->addMenu(tr("&Export"));
    const auto addExport = [this, exportMenu](const QString &text, const QString &title, const QString &filter,
                                              bool (DesignWorkspace::*fn)(const QString &)) {
        exportMenu->addAction(text, this, [this, title, filter, fn] { exportInteractive(title, filter, fn); });
    };
    addExport(tr("Trajectory CSV…"), tr("Export trajectory"), tr("CSV (*.csv)"), &DesignWorkspace::exportTrajectoryCsv);
    addExport(tr("Sweep CSV…"), tr("Export sweep"), tr("CSV (*.csv)"), &DesignWorkspace::exportSweepCsv);
    addExport(tr("Firmware header…"), tr("Export firmware header"), tr("C header (*.h)"),
              &DesignWorkspace::exportFirmwareHeader);
    exportMenu->addSeparator();
    addExport(tr("Canvas as PNG…"), tr("Export canvas"), tr("PNG image (*.png)"), &DesignWorkspace::exportCanvasPng);
    addExport(tr("Canvas as SVG…"), tr("Export canvas"), tr("SVG image (*.svg)"), &DesignWorkspace::exportCanvasSvg);
    exportMenu->addSeparator();
    const std::pair<Plot, QString> plots[] = {{Plot::Family, tr("cos φ plot (Fig. 5)")},
                                              {Plot::Cost, tr("J plot")},
                                              {Plot::Range, tr("Δθ_A plot")}};
    for (const auto &[which, name] : plots) {
        exportMenu->addAction(tr("%1 as PNG…").arg(name), this, [this, which = which] {
            const QSize size = askPngSize();
            if (size.isEmpty())
                return;
            const QString path = askSavePath(tr("Export plot"), tr("PNG image (*.png)"));
            if (!path.isEmpty())
                exportPlotPng(which, path, size);
        });
        exportMenu->addAction(tr("%1 as SVG…").arg(name), this, [this, which = which] {
            const QString path = askSavePath(tr("Export plot"), tr("SVG image (*.svg)"));
            if (!path.isEmpty())
                exportPlotSvg(which, path);
        });
    }
    m_partsExport = new PartsExport(
        this, m_window, [this](const QString &title, const QString &text) { showError(title, text); },
        [this](const QString &title, const QString &filter) { return askSavePath(title, filter); });
    m_partsExport->addActions(exportMenu);
    connect(m_partsExport, &PartsExport::stlFinished, this, [this](bool ok, const QString &message) {
        if (ok)
            showMessage(message, 4000);
    });

    // Edit and Design stand between File and View.
    QMenuBar *bar = m_window->menuBar();
    QMenu *edit = new QMenu(tr("&Edit"), bar);
    bar->insertMenu(view->menuAction(), edit);
    QAction *undoAction = undo->createUndoAction(this, tr("&Undo"));
    undoAction->setShortcut(QKeySequence::Undo);
    undoAction->setIcon(st->standardIcon(QStyle::SP_ArrowBack));
    QAction *redoAction = undo->createRedoAction(this, tr("&Redo"));
    redoAction->setShortcut(QKeySequence::Redo);
    redoAction->setIcon(st->standardIcon(QStyle::SP_ArrowForward));
    edit->addAction(undoAction);
    edit->addAction(redoAction);
    edit->addSeparator();
    QAction *pin = edit->addAction(tr("&Pin as reference"), m_model, &DesignModel::pinReference);
    pin->setIcon(st->standardIcon(QStyle::SP_DialogApplyButton));
    pin->setToolTip(tr("Pin the current design as the reference to compare against"));
    edit->addAction(tr("&Clear reference"), m_model, &DesignModel::clearReference);

    QMenu *design = new QMenu(tr("&Design"), bar);
    bar->insertMenu(view->menuAction(), design);
    QAction *optimize = design->addAction(st->standardIcon(QStyle::SP_MediaSeekForward), tr("&Optimise…"), this,
                                          &DesignWorkspace::showOptimizeDialog);
    optimize->setShortcut(Qt::CTRL | Qt::Key_R);
    optimize->setToolTip(tr("Optimise R_A, R_B, H, L on a worker thread"));
    design->addAction(tr("Use the optimal &start angle"), this, [this] {
        DesignState next = m_model->state();
        next.document.thetaA0.reset();
        m_model->apply(next, tr("Use the optimal start angle"));
    });
    QAction *play = design->addAction(st->standardIcon(QStyle::SP_MediaPlay), tr("&Play stroke"), m_preview,
                                      &StrokePreview::play);
    play->setShortcut(Qt::Key_F5);

    QAction *fit = view->addAction(st->standardIcon(QStyle::SP_TitleBarMaxButton), tr("&Fit to view"),
                                   m_canvas, &DesignCanvas::fitToView);
    fit->setShortcut(Qt::Key_F);
    QAction *zoomIn = view->addAction(tr("Zoom &in"), m_canvas, [this] { m_canvas->zoomBy(1.25); });
    zoomIn->setShortcut(QKeySequence::ZoomIn);
    QAction *zoomOut = view->addAction(tr("Zoom &out"), m_canvas, [this] { m_canvas->zoomBy(0.8); });
    zoomOut->setShortcut(QKeySequence::ZoomOut);
    view->addSeparator();
    QMenu *unitsMenu = view->addMenu(tr("&Angles in"));
    m_unitGroup = new QActionGroup(this);
    QAction *deg = unitsMenu->addAction(tr("&Degrees"));
    QAction *rad = unitsMenu->addAction(tr("&Radians"));
    for (QAction *a : {deg, rad}) {
        a->setCheckable(true);
        m_unitGroup->addAction(a);
    }
    deg->setData(units::angleUnitName(AngleUnit::Degrees));
    rad->setData(units::angleUnitName(AngleUnit::Radians));
    deg->setChecked(m_unit == AngleUnit::Degrees);
    rad->setChecked(m_unit == AngleUnit::Radians);
    connect(m_unitGroup, &QActionGroup::triggered, this,
            [this](QAction *a) { setAngleUnit(units::angleUnitFromName(a->data().toString())); });

    toolBar->addAction(newAction);
    toolBar->addAction(openAction);
    toolBar->addAction(saveAction);
    toolBar->addSeparator();
    toolBar->addAction(undoAction);
    toolBar->addAction(redoAction);
    toolBar->addSeparator();
    toolBar->addAction(fit);
    toolBar->addAction(optimize);
    toolBar->addAction(pin);

    updateRecentMenu();
}

OptimizeDialog *DesignWorkspace::optimizeDialog()
{
    if (!m_optimize) {
        m_optimize = new OptimizeDialog(m_model, m_window);
        connect(m_optimize, &OptimizeDialog::resultReady, this, [this](const DesignOptimizationResult &r) {
            addToHistory(r);
            if (r.feasible && !r.cancelled)
                applyOptimization(r);
        });
        connect(m_optimize, &OptimizeDialog::paretoRequested, this, &DesignWorkspace::showParetoView);
    }
    return m_optimize;
}

ParetoView *DesignWorkspace::paretoView()
{
    if (!m_pareto)
        m_pareto = new ParetoView(m_model, m_canvas, m_window);
    return m_pareto;
}

void DesignWorkspace::showParetoView(const DesignOptimizationSpec &spec)
{
    ParetoView *view = paretoView();
    view->setSpec(spec);
    view->show();
    view->raise();
    view->activateWindow();
}

void DesignWorkspace::showOptimizeDialog()
{
    OptimizeDialog *dialog = optimizeDialog(); // bounds start around the design it was first opened on
    dialog->show();
    dialog->raise();
    dialog->activateWindow();
}

void DesignWorkspace::addToHistory(const DesignOptimizationResult &r)
{
    m_results.push_back(r);
    const Geometry &g = r.optimized.geometry;
    QString text = r.objective == DesignObjective::J
                       ? tr("%1 · J %2 → %3 · R_A %4 · R_B %5 · H %6 · L %7")
                             .arg(r.algorithm, units::number(r.initialStroke.costJ, 5), units::number(r.stroke.costJ, 5),
                                  units::mm(g.rA, 1), units::mm(g.rB, 1), units::mm(g.h, 1), units::mm(g.l, 1))
                       : tr("%1 · %2 → %3 · R_A %4 · R_B %5 · H %6 · L %7")
                             .arg(r.algorithm, OptimizeDialog::objectiveText(r.objective, r.initialObjectiveValue),
                                  OptimizeDialog::objectiveText(r.objective, r.objectiveValue), units::mm(g.rA, 1),
                                  units::mm(g.rB, 1), units::mm(g.h, 1), units::mm(g.l, 1));
    if (r.cancelled)
        text += tr(" · cancelled");
    if (!r.feasible)
        text += tr(" · no feasible design");
    m_history->addItem(text);
    m_history->setCurrentRow(m_history->count() - 1);
}

void DesignWorkspace::applyOptimization(const DesignOptimizationResult &result)
{
    DesignState next = m_model->state();
    next.document.design = result.optimized;
    next.document.thetaA0.reset();
    m_model->apply(next, tr("Optimise design (%1)").arg(result.algorithm));
}

void DesignWorkspace::setAngleUnit(AngleUnit unit)
{
    m_unit = unit;
    m_panel->setAngleUnit(unit);
    m_plots->setAngleUnit(unit);
    m_tension->setAngleUnit(unit);
    m_preview->setAngleUnit(unit);
    m_compare->setAngleUnit(unit);
    m_canvas->setAngleUnit(unit);
    settings::setValue(settings::kAngleUnit, units::angleUnitName(unit));
    if (m_unitGroup) {
        const auto actions = m_unitGroup->actions();
        for (QAction *a : actions)
            a->setChecked(a->data().toString() == units::angleUnitName(unit));
    }
    updateStatus();
}

void DesignWorkspace::setDocument(const DesignDocument &doc, const QString &path)
{
    m_builtIn = false;
    m_model->resetDocument(doc, path);
    m_canvas->resetView();
    Q_EMIT documentNameChanged();
}

void DesignWorkspace::newDocument()
{
    if (!maybeSave())
        return;
    Result<DesignDocument> doc = loadDesignDocument(kDefaultDesign);
    setDocument(doc.ok() ? doc.value() : DesignDocument{}, QString());
    m_builtIn = true; // the built hand, until it is saved under a name or another file opens
    Q_EMIT documentNameChanged();
}

bool DesignWorkspace::openFile(const QString &path)
{
    Result<DesignDocument> doc = loadDesignDocument(path);
    if (!doc.ok()) {
        showError(tr("Cannot open design"), tr("%1\n\n%2").arg(QDir::toNativeSeparators(path), doc.errorString()));
        return false;
    }
    setDocument(doc.value(), path);
    settings::setValue(settings::kLastFolder, QFileInfo(path).absolutePath());
    settings::addRecentFile(QFileInfo(path).absoluteFilePath());
    updateRecentMenu();
    showMessage(tr("Opened %1").arg(QFileInfo(path).fileName()), 4000);
    return true;
}

void DesignWorkspace::openFileInteractive()
{
    if (!maybeSave())
        return;
    const QString path = QFileDialog::getOpenFileName(m_window, tr("Open design"),
                                                      settings::value(settings::kLastFolder).toString(),
                                                      designFilter());
    if (!path.isEmpty())
        openFile(path);
}

DesignDocument DesignWorkspace::documentToSave() const
{
    return m_model->state().document;
}

bool DesignWorkspace::saveTo(const QString &path)
{
    const Status s = saveDesignDocument(documentToSave(), path);
    if (!s.ok()) {
        showError(tr("Cannot save design"), s.errorString());
        return false;
    }
    m_model->setFilePath(path);
    m_model->markSaved();
    settings::setValue(settings::kLastFolder, QFileInfo(path).absolutePath());
    settings::addRecentFile(QFileInfo(path).absoluteFilePath());
    updateRecentMenu();
    Q_EMIT documentNameChanged();
    showMessage(tr("Saved %1").arg(QFileInfo(path).fileName()), 4000);
    return true;
}

bool DesignWorkspace::save()
{
    const QString path = m_model->filePath();
    if (path.isEmpty() || path.startsWith(QLatin1Char(':')))
        return saveAs();
    return saveTo(path);
}

bool DesignWorkspace::saveAs()
{
    QString path = askSavePath(tr("Save design"), designFilter());
    if (path.isEmpty())
        return false;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".json");
    return saveTo(path);
}

QString DesignWorkspace::askSavePath(const QString &title, const QString &filter)
{
    return m_savePathQuestion ? m_savePathQuestion(title, filter) : QString();
}

void DesignWorkspace::showError(const QString &title, const QString &text)
{
    if (m_messageSink)
        m_messageSink(title, text);
}

void DesignWorkspace::showMessage(const QString &text, int timeoutMs)
{
    m_window->statusBar()->showMessage(text, timeoutMs);
}

bool DesignWorkspace::maybeSave()
{
    if (!m_model->isModified())
        return true;
    const QMessageBox::StandardButton answer =
        m_saveQuestion ? m_saveQuestion(tr("The design has unsaved changes. Save them?")) : QMessageBox::Cancel;
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

QString DesignWorkspace::documentName() const
{
    const QString path = m_model->filePath();
    if (!path.isEmpty() && !path.startsWith(QLatin1Char(':')))
        return QFileInfo(path).fileName();
    return m_builtIn ? tr("Table III (built-in)") : tr("Untitled");
}

bool DesignWorkspace::isModified() const
{
    return m_model->isModified();
}

void DesignWorkspace::updateStatus()
{
    const DesignAnalysis &a = m_model->analysis();
    const Stroke &s = a.stroke;
    const bool ok = a.valid && s.feasible;
    m_cosPhiLabel->setText(tr("cos φ0 %1").arg(a.startPose.valid ? units::number(a.startPose.cosPhi, 4)
                                                                  : QStringLiteral("—")));
    m_strokeLabel->setText(tr("Δθ_A %1").arg(ok ? units::angle(s.deltaThetaA, m_unit) : QStringLiteral("—")));
    m_costLabel->setText(tr("J %1").arg(ok ? units::number(s.costJ, 5) : QStringLiteral("—")));
    m_problem = a.problem(m_unit);
    m_problemLabel->setToolTip(m_problem);
    elideProblem();
}

void DesignWorkspace::elideProblem()
{
    const int room = std::max(0, m_problemLabel->width() - 4);
    const QString shown = m_problemLabel->fontMetrics().elidedText(m_problem, Qt::ElideRight, room);
    if (m_problemLabel->text() != shown)
        m_problemLabel->setText(shown);
}

bool DesignWorkspace::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == m_statusBar && (event->type() == QEvent::Resize || event->type() == QEvent::LayoutRequest))
        QMetaObject::invokeMethod(this, &DesignWorkspace::elideProblem, Qt::QueuedConnection);
    return QObject::eventFilter(watched, event);
}

void DesignWorkspace::updateRecentMenu()
{
    m_recentMenu->clear();
    const QStringList files = settings::value(settings::kRecentFiles).toStringList();
    for (const QString &f : files) {
        m_recentMenu->addAction(QDir::toNativeSeparators(f), this, [this, f] {
            if (maybeSave())
                openFile(f);
        });
    }
    m_recentMenu->setEnabled(!files.isEmpty());
}

bool DesignWorkspace::writeExport(const QString &path, const QByteArray &bytes)
{
    const Status s = writeFileAtomically(path, bytes);
    if (!s.ok()) {
        showError(tr("Export failed"), s.errorString());
        return false;
    }
    showMessage(tr("Exported %1").arg(QFileInfo(path).fileName()), 4000);
    return true;
}

void DesignWorkspace::exportInteractive(const QString &title, const QString &filter,
                                   bool (DesignWorkspace::*fn)(const QString &))
{
    const QString path = askSavePath(title, filter);
    if (!path.isEmpty()) {
        settings::setValue(settings::kLastFolder, QFileInfo(path).absolutePath());
        (this->*fn)(path);
    }
}

bool DesignWorkspace::exportTrajectoryCsv(const QString &path)
{
    const DesignAnalysis &a = m_model->analysis();
    if (!a.valid || !a.stroke.feasible) {
        showError(tr("Export failed"), tr("No feasible stroke to export: %1").arg(a.problem()));
        return false;
    }
    const double step = std::max(a.stroke.deltaThetaA / 500.0, DesignLimits::minStep);
    Result<std::vector<TrajectorySample>> samples =
        sampleTrajectory(m_model->design(), a.thetaA0, a.stroke.deltaThetaA, step);
    if (!samples.ok()) {
        showError(tr("Export failed"), samples.errorString());
        return false;
    }
    return writeExport(path, trajectoryCsv(m_model->design(), a.stroke, samples.value()));
}

bool DesignWorkspace::exportSweepCsv(const QString &path)
{
    const DesignAnalysis &a = m_model->analysis();
    if (!a.valid) {
        showError(tr("Export failed"), a.error);
        return false;
    }
    return writeExport(path, sweepCsv(a.sweep));
}

bool DesignWorkspace::exportFirmwareHeader(const QString &path)
{
    const DesignAnalysis &a = m_model->analysis();
    if (!a.valid || !a.stroke.feasible) {
        showError(tr("Export failed"), tr("No feasible stroke to export: %1").arg(a.problem()));
        return false;
    }
    if (!a.operatingPoint) {
        showError(tr("Export failed"), a.operatingPointError);
        return false;
    }
    return writeExport(path, firmwareHeader(documentToSave(), *a.operatingPoint));
}

bool DesignWorkspace::exportCanvasPng(const QString &path)
{
    QString error;
    if (!m_canvas->exportPng(path, &error)) {
        showError(tr("Export failed"), error);
        return false;
    }
    return true;
}

bool DesignWorkspace::exportCanvasSvg(const QString &path)
{
    QString error;
    if (!m_canvas->exportSvg(path, &error)) {
        showError(tr("Export failed"), error);
        return false;
    }
    return true;
}

PlotWidget *DesignWorkspace::plot(Plot which) const
{
    switch (which) {
    case Plot::Family: return m_plots->familyPlot();
    case Plot::Cost: return m_plots->costPlot();
    case Plot::Range: return m_plots->rangePlot();
    }
    return nullptr;
}

bool DesignWorkspace::exportPlotPng(Plot which, const QString &path, QSize pixels)
{
    if (!plot(which)->savePng(path, pixels)) {
        showError(tr("Export failed"), tr("Cannot write %1.").arg(QDir::toNativeSeparators(path)));
        return false;
    }
    showMessage(tr("Exported %1").arg(QFileInfo(path).fileName()), 4000);
    return true;
}

bool DesignWorkspace::exportPlotSvg(Plot which, const QString &path)
{
    if (!plot(which)->saveSvg(path)) {
        showError(tr("Export failed"), tr("Cannot write %1.").arg(QDir::toNativeSeparators(path)));
        return false;
    }
    showMessage(tr("Exported %1").arg(QFileInfo(path).fileName()), 4000);
    return true;
}

QSize DesignWorkspace::askPngSize()
{
    if (m_pngSizeQuestion)
        return m_pngSizeQuestion();
    QDialog dialog(m_window);
    dialog.setWindowTitle(tr("PNG size"));
    auto *width = new QSpinBox(&dialog);
    auto *height = new QSpinBox(&dialog);
    for (QSpinBox *box : {width, height}) {
        box->setRange(100, 10000);
        box->setSuffix(tr(" px"));
    }
    width->setValue(1600);
    height->setValue(1000);
    auto *form = new QFormLayout(&dialog);
    form->addRow(tr("Width"), width);
    form->addRow(tr("Height"), height);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    form->addRow(buttons);
    if (dialog.exec() != QDialog::Accepted)
        return {};
    return QSize(width->value(), height->value());
}

void DesignWorkspace::restoreSettings()
{
    m_plots->setThreshold(settings::value(settings::kThreshold).toDouble());
    setAngleUnit(units::angleUnitFromName(settings::value(settings::kAngleUnit).toString()));
}

void DesignWorkspace::saveSettings() const
{
    settings::setValue(settings::kThreshold, m_plots->threshold());
}

void DesignWorkspace::shutdown()
{
    if (m_optimize)
        m_optimize->cancel();
    if (m_pareto)
        m_pareto->cancel();
}

} // namespace dextra
