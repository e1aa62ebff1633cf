// SPDX-License-Identifier: GPL-3.0-or-later
#include "mainwindow.h"

#include "aboutdialog.h"

#include "analysisplots.h"
#include "comparepanel.h"
#include "designcanvas.h"
#include "designmodel.h"
#include "language.h"
#include "optimizationrunner.h"
#include "optimizedialog.h"
#include "parameterpanel.h"
#include "plotwidget.h"
#include "settings.h"
#include "strokepreview.h"

#include "dextra/core/exports.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QJsonObject>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QMimeData>
#include <QPainter>
#include <QPushButton>
#include <QScrollArea>
#include <QStatusBar>
#include <QStyle>
#include <QTabWidget>
#include <QToolBar>
#include <QUndoStack>
#include <QVBoxLayout>

namespace dextra {

namespace {

const QString kDefaultDesign = QStringLiteral(":/designs/table3.json");
const QString kStudioKey = QStringLiteral("studio");
const QString kStartAngleKey = QStringLiteral("theta_A0");

QString designFilter()
{
    return MainWindow::tr("Dextra designs (*.json);;All files (*)");
}

} // namespace

MainWindow::MainWindow(QWidget *parent)
    : QMainWindow(parent)
    , m_model(new DesignModel(this))
    , m_workspaces(new QTabWidget(this))
    , m_canvas(new DesignCanvas(m_model, this))
    , m_panel(new ParameterPanel(m_model, this))
    , m_plots(new AnalysisPlots(m_model, this))
    , m_preview(new StrokePreview(m_model, this))
    , m_compare(new ComparePanel(m_model, this))
    , m_history(new QListWidget(this))
    , m_pointerLabel(new QLabel(this))
    , m_cosPhiLabel(new QLabel(this))
    , m_strokeLabel(new QLabel(this))
    , m_costLabel(new QLabel(this))
{
    setObjectName(QStringLiteral("mainWindow"));
    setAcceptDrops(true);
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);

    m_workspaces->setObjectName(QStringLiteral("workspaces"));
    m_workspaces->setDocumentMode(true);
    m_workspaces->addTab(m_canvas, tr("Design"));
    setCentralWidget(m_workspaces);

    createDocks();
    createActions();

    m_pointerLabel->setObjectName(QStringLiteral("pointerLabel"));
    m_cosPhiLabel->setObjectName(QStringLiteral("cosPhiLabel"));
    m_strokeLabel->setObjectName(QStringLiteral("strokeLabel"));
    m_costLabel->setObjectName(QStringLiteral("costLabel"));
    for (QLabel *l : {m_pointerLabel, m_cosPhiLabel, m_strokeLabel, m_costLabel}) {
        l->setMinimumWidth(120);
        statusBar()->addPermanentWidget(l);
    }
    m_pointerLabel->setMinimumWidth(200);

    connect(m_canvas, &DesignCanvas::pointerMoved, this, [this](double x, double y) {
        m_pointerLabel->setText(tr("x %1  y %2").arg(units::mm(x, 1), units::mm(y, 1)));
    });
    connect(m_canvas, &DesignCanvas::pointerLeft, this, [this] { m_pointerLabel->setText(QString()); });
    connect(m_preview, &StrokePreview::previewAngleChanged, m_canvas, &DesignCanvas::setPreviewAngle);
    connect(m_model, &DesignModel::analysisChanged, this, &MainWindow::updateStatus);
    connect(m_model, &DesignModel::modifiedChanged, this, &MainWindow::updateTitle);
    connect(m_model, &DesignModel::filePathChanged, this, &MainWindow::updateTitle);
    connect(m_model->undoStack(), &QUndoStack::indexChanged, this, &MainWindow::updateTitle);
    connect(m_workspaces, &QTabWidget::currentChanged, this, [this](int index) {
        // The design docks belong to the Design workspace.
        const bool design = m_workspaces->widget(index) == m_canvas;
        for (QDockWidget *dock : m_designDocks)
            dock->setVisible(design && dock->property("dextraWanted").toBool());
    });

    m_messageSink = [this](const QString &title, const QString &text) { QMessageBox::warning(this, title, text); };
    m_saveQuestion = [this](const QString &text) {
        return QMessageBox::question(this, tr("Unsaved changes"), text,
                                     QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel,
                                     QMessageBox::Save);
    };
    m_savePathQuestion = [this](const QString &title, const QString &filter) {
        return QFileDialog::getSaveFileName(this, title, settings::value(settings::kLastFolder).toString(), filter);
    };

    resize(1400, 900);
    restoreSettings();
    updateTitle();
    updateStatus();
}

MainWindow::~MainWindow() = default;

void MainWindow::createDocks()
{
    const auto makeDock = [this](const QString &title, const QString &name, QWidget *content,
                                 Qt::DockWidgetArea area) {
        auto *dock = new QDockWidget(title, this);
        dock->setObjectName(name); // saveState()/restoreState() need it
        dock->setWidget(content);
        addDockWidget(area, dock);
        dock->setProperty("dextraWanted", true);
        connect(dock->toggleViewAction(), &QAction::triggered, dock,
                [dock](bool on) { dock->setProperty("dextraWanted", on); });
        m_designDocks.push_back(dock);
        return dock;
    };
    m_preview->addSideWidget(m_panel->resultBox());
    auto *scroll = new QScrollArea(this);
    scroll->setWidget(m_panel);
    scroll->setWidgetResizable(true);
    scroll->setMinimumWidth(m_panel->sizeHint().width() + 24);
    makeDock(tr("Parameters"), QStringLiteral("parametersDock"), scroll, Qt::LeftDockWidgetArea);
    makeDock(tr("Plots"), QStringLiteral("plotsDock"), m_plots, Qt::RightDockWidgetArea);
    QDockWidget *preview = makeDock(tr("Stroke"), QStringLiteral("previewDock"), m_preview,
                                    Qt::BottomDockWidgetArea);

    m_history->setObjectName(QStringLiteral("historyList"));
    auto *historyBox = new QWidget(this);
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
    splitDockWidget(preview, compare, Qt::Horizontal);
    tabifyDockWidget(compare, history);
    compare->raise();
    resizeDocks({preview}, {235}, Qt::Vertical);
    resizeDocks({preview, compare}, {700, 560}, Qt::Horizontal);
}

void MainWindow::createActions()
{
    QUndoStack *undo = m_model->undoStack();
    QStyle *st = style();

    QMenu *file = menuBar()->addMenu(tr("&File"));
    QAction *newAction = file->addAction(st->standardIcon(QStyle::SP_FileIcon), tr("&New"), this,
                                         &MainWindow::newDocument);
    newAction->setShortcut(QKeySequence::New);
    newAction->setToolTip(tr("New design (the built hand, Table III)"));
    QAction *openAction = file->addAction(st->standardIcon(QStyle::SP_DialogOpenButton), tr("&Open…"), this,
                                          &MainWindow::openFileInteractive);
    openAction->setShortcut(QKeySequence::Open);
    m_recentMenu = file->addMenu(tr("Open &Recent"));
    QAction *saveAction = file->addAction(st->standardIcon(QStyle::SP_DialogSaveButton), tr("&Save"), this,
                                          &MainWindow::save);
    saveAction->setShortcut(QKeySequence::Save);
    QAction *saveAsAction = file->addAction(tr("Save &As…"), this, &MainWindow::saveAs);
    saveAsAction->setShortcut(QKeySequence::SaveAs);
    file->addSeparator();
    QMenu *exportMenu = file->addMenu(tr("&Export"));
    exportMenu->addAction(tr("Trajectory CSV…"), this, [this] {
        exportInteractive(tr("Export trajectory"), tr("CSV (*.csv)"), &MainWindow::exportTrajectoryCsv);
    });
    exportMenu->addAction(tr("Sweep CSV…"), this, [this] {
        exportInteractive(tr("Export sweep"), tr("CSV (*.csv)"), &MainWindow::exportSweepCsv);
    });
    exportMenu->addAction(tr("Firmware header…"), this, [this] {
        exportInteractive(tr("Export firmware header"), tr("C header (*.h)"), &MainWindow::exportFirmwareHeader);
    });
    exportMenu->addSeparator();
    exportMenu->addAction(tr("Canvas as PNG…"), this, [this] {
        exportInteractive(tr("Export canvas"), tr("PNG image (*.png)"), &MainWindow::exportCanvasPng);
    });
    exportMenu->addAction(tr("Canvas as SVG…"), this, [this] {
        exportInteractive(tr("Export canvas"), tr("SVG image (*.svg)"), &MainWindow::exportCanvasSvg);
    });
    exportMenu->addAction(tr("Plots as PNG…"), this, [this] {
        exportInteractive(tr("Export plots"), tr("PNG image (*.png)"), &MainWindow::exportPlotsPng);
    });
    file->addSeparator();
    QAction *quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    QMenu *edit = menuBar()->addMenu(tr("&Edit"));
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

    QMenu *design = menuBar()->addMenu(tr("&Design"));
    QAction *optimize = design->addAction(st->standardIcon(QStyle::SP_MediaSeekForward), tr("&Optimise…"), this,
                                          &MainWindow::showOptimizeDialog);
    optimize->setShortcut(Qt::CTRL | Qt::Key_R);
    optimize->setToolTip(tr("Optimise R_A, R_B, H, L on a worker thread"));
    design->addAction(tr("Use the optimal &start angle"), this, [this] {
        DesignState next = m_model->state();
        next.startAngle.reset();
        m_model->apply(next, tr("Use the optimal start angle"));
    });
    QAction *play = design->addAction(st->standardIcon(QStyle::SP_MediaPlay), tr("&Play stroke"), m_preview,
                                      &StrokePreview::play);
    play->setShortcut(Qt::Key_F5);

    m_viewMenu = menuBar()->addMenu(tr("&View"));
    QAction *fit = m_viewMenu->addAction(st->standardIcon(QStyle::SP_TitleBarMaxButton), tr("&Fit to view"),
                                         m_canvas, &DesignCanvas::fitToView);
    fit->setShortcut(Qt::Key_F);
    QAction *zoomIn = m_viewMenu->addAction(tr("Zoom &in"), m_canvas, [this] { m_canvas->zoomBy(1.25); });
    zoomIn->setShortcut(QKeySequence::ZoomIn);
    QAction *zoomOut = m_viewMenu->addAction(tr("Zoom &out"), m_canvas, [this] { m_canvas->zoomBy(0.8); });
    zoomOut->setShortcut(QKeySequence::ZoomOut);
    m_viewMenu->addSeparator();
    QMenu *unitsMenu = m_viewMenu->addMenu(tr("&Angles in"));
    m_unitGroup = new QActionGroup(this);
    QAction *deg = unitsMenu->addAction(tr("&Degrees"));
    QAction *rad = unitsMenu->addAction(tr("&Radians"));
    for (QAction *a : {deg, rad}) {
        a->setCheckable(true);
        m_unitGroup->addAction(a);
    }
    deg->setData(units::angleUnitName(AngleUnit::Degrees));
    rad->setData(units::angleUnitName(AngleUnit::Radians));
    deg->setChecked(true);
    connect(m_unitGroup, &QActionGroup::triggered, this,
            [this](QAction *a) { setAngleUnit(units::angleUnitFromName(a->data().toString())); });
    QMenu *languageMenu = m_viewMenu->addMenu(tr("&Language"));
    auto *languages = new QActionGroup(this);
    const QString savedLanguage = settings::value(settings::kLanguage).toString();
    const QList<Language> available = availableLanguages();
    for (const Language &l : available) {
        QAction *a = languageMenu->addAction(l.nativeName);
        a->setCheckable(true);
        a->setChecked(l.code == savedLanguage);
        a->setData(l.code);
        languages->addAction(a);
    }
    connect(languages, &QActionGroup::triggered, this, [this](QAction *a) {
        settings::setValue(settings::kLanguage, a->data().toString());
        statusBar()->showMessage(tr("The language changes when Dextra Studio starts again."), 6000);
    });
    m_viewMenu->addSeparator();
    for (QDockWidget *dock : m_designDocks)
        m_viewMenu->addAction(dock->toggleViewAction());

    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About Dextra Studio"), this, [this] { AboutDialog(this).exec(); });

    QToolBar *bar = addToolBar(tr("Main"));
    bar->setObjectName(QStringLiteral("mainToolBar"));
    bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    bar->addAction(newAction);
    bar->addAction(openAction);
    bar->addAction(saveAction);
    bar->addSeparator();
    bar->addAction(undoAction);
    bar->addAction(redoAction);
    bar->addSeparator();
    bar->addAction(fit);
    bar->addAction(optimize);
    bar->addAction(pin);
    m_viewMenu->addAction(bar->toggleViewAction());

    updateRecentMenu();
}

int MainWindow::addWorkspace(QWidget *workspace, const QString &title)
{
    return m_workspaces->addTab(workspace, title);
}

OptimizeDialog *MainWindow::optimizeDialog()
{
    if (!m_optimize) {
        m_optimize = new OptimizeDialog(m_model, this);
        connect(m_optimize, &OptimizeDialog::resultReady, this, [this](const DesignOptimizationResult &r) {
            addToHistory(r);
            if (r.feasible && !r.cancelled)
                applyOptimization(r);
        });
    }
    return m_optimize;
}

void MainWindow::showOptimizeDialog()
{
    OptimizeDialog *dialog = optimizeDialog(); // bounds start around the design it was first opened on
    dialog->show();
    dialog->raise();
    dialog->activateWindow();
}

void MainWindow::addToHistory(const DesignOptimizationResult &r)
{
    m_results.push_back(r);
    const Geometry &g = r.optimized.geometry;
    QString text = tr("%1 · J %2 → %3 · R_A %4 · R_B %5 · H %6 · L %7")
                       .arg(r.algorithm, units::number(r.initialStroke.costJ, 5), units::number(r.stroke.costJ, 5),
                            units::mm(g.rA, 1), units::mm(g.rB, 1), units::mm(g.h, 1), units::mm(g.l, 1));
    if (r.cancelled)
        text += tr(" · cancelled");
    if (!r.feasible)
        text += tr(" · no feasible design");
    m_history->addItem(text);
    m_history->setCurrentRow(m_history->count() - 1);
}

void MainWindow::applyOptimization(const DesignOptimizationResult &result)
{
    DesignState next = m_model->state();
    next.document.design = result.optimized;
    next.startAngle.reset();
    m_model->apply(next, tr("Optimise design (%1)").arg(result.algorithm));
}

void MainWindow::setAngleUnit(AngleUnit unit)
{
    m_unit = unit;
    m_panel->setAngleUnit(unit);
    m_plots->setAngleUnit(unit);
    m_preview->setAngleUnit(unit);
    m_compare->setAngleUnit(unit);
    settings::setValue(settings::kAngleUnit, units::angleUnitName(unit));
    const auto actions = m_unitGroup->actions();
    for (QAction *a : actions)
        a->setChecked(a->data().toString() == units::angleUnitName(unit));
    updateStatus();
}

void MainWindow::setDocument(const DesignDocument &doc, const QString &path)
{
    m_model->resetDocument(doc, path);
    m_canvas->resetView();
    updateTitle();
}

void MainWindow::newDocument()
{
    if (!maybeSave())
        return;
    Result<DesignDocument> doc = loadDesignDocument(kDefaultDesign);
    setDocument(doc.ok() ? doc.value() : DesignDocument{}, QString());
}

bool MainWindow::openFile(const QString &path)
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
    statusBar()->showMessage(tr("Opened %1").arg(QFileInfo(path).fileName()), 4000);
    return true;
}

void MainWindow::openFileInteractive()
{
    if (!maybeSave())
        return;
    const QString path = QFileDialog::getOpenFileName(this, tr("Open design"),
                                                      settings::value(settings::kLastFolder).toString(),
                                                      designFilter());
    if (!path.isEmpty())
        openFile(path);
}

DesignDocument MainWindow::documentToSave() const
{
    DesignDocument doc = m_model->state().document;
    QJsonObject studio = doc.extra.value(kStudioKey).toObject();
    if (m_model->state().startAngle)
        studio.insert(kStartAngleKey, *m_model->state().startAngle);
    else
        studio.remove(kStartAngleKey);
    if (studio.isEmpty())
        doc.extra.remove(kStudioKey);
    else
        doc.extra.insert(kStudioKey, studio);
    return doc;
}

bool MainWindow::saveTo(const QString &path)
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
    updateTitle();
    statusBar()->showMessage(tr("Saved %1").arg(QFileInfo(path).fileName()), 4000);
    return true;
}

bool MainWindow::save()
{
    const QString path = m_model->filePath();
    if (path.isEmpty() || path.startsWith(QLatin1Char(':')))
        return saveAs();
    return saveTo(path);
}

bool MainWindow::saveAs()
{
    QString path = askSavePath(tr("Save design"), designFilter());
    if (path.isEmpty())
        return false;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".json");
    return saveTo(path);
}

QString MainWindow::askSavePath(const QString &title, const QString &filter)
{
    return m_savePathQuestion ? m_savePathQuestion(title, filter) : QString();
}

void MainWindow::showError(const QString &title, const QString &text)
{
    if (m_messageSink)
        m_messageSink(title, text);
}

bool MainWindow::maybeSave()
{
    if (!m_model->isModified())
        return true;
    const QMessageBox::StandardButton answer =
        m_saveQuestion ? m_saveQuestion(tr("The design has unsaved changes. Save them?")) : QMessageBox::Cancel;
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    if (m_optimize)
        m_optimize->cancel();
    saveSettings();
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent *event)
{
    const QList<QUrl> urls = event->mimeData()->urls();
    if (!urls.isEmpty() && urls.constFirst().isLocalFile())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent *event)
{
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.isEmpty() || !urls.constFirst().isLocalFile())
        return;
    event->acceptProposedAction();
    if (maybeSave())
        openFile(urls.constFirst().toLocalFile());
}

void MainWindow::updateTitle()
{
    const QString path = m_model->filePath();
    const QString name = path.isEmpty() || path.startsWith(QLatin1Char(':')) ? tr("Untitled")
                                                                              : QFileInfo(path).fileName();
    setWindowTitle(tr("%1[*] — Dextra Studio").arg(name));
    setWindowModified(m_model->isModified());
}

void MainWindow::updateStatus()
{
    const DesignAnalysis &a = m_model->analysis();
    const Stroke &s = a.stroke;
    const bool ok = a.valid && s.feasible;
    m_cosPhiLabel->setText(tr("cos φ0 %1").arg(a.startPose.valid ? units::number(a.startPose.cosPhi, 4)
                                                                  : QStringLiteral("—")));
    m_strokeLabel->setText(tr("Δθ_A %1").arg(ok ? units::angle(s.deltaThetaA, m_unit) : QStringLiteral("—")));
    m_costLabel->setText(tr("J %1").arg(ok ? units::number(s.costJ, 5) : QStringLiteral("—")));
    const QString problem = a.problem();
    if (!problem.isEmpty())
        statusBar()->showMessage(problem);
    else
        statusBar()->clearMessage();
}

void MainWindow::updateRecentMenu()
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

bool MainWindow::writeExport(const QString &path, const QByteArray &bytes)
{
    const Status s = writeFileAtomically(path, bytes);
    if (!s.ok()) {
        showError(tr("Export failed"), s.errorString());
        return false;
    }
    statusBar()->showMessage(tr("Exported %1").arg(QFileInfo(path).fileName()), 4000);
    return true;
}

void MainWindow::exportInteractive(const QString &title, const QString &filter,
                                   bool (MainWindow::*fn)(const QString &))
{
    const QString path = askSavePath(title, filter);
    if (!path.isEmpty()) {
        settings::setValue(settings::kLastFolder, QFileInfo(path).absolutePath());
        (this->*fn)(path);
    }
}

bool MainWindow::exportTrajectoryCsv(const QString &path)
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

bool MainWindow::exportSweepCsv(const QString &path)
{
    const DesignAnalysis &a = m_model->analysis();
    if (!a.valid) {
        showError(tr("Export failed"), a.error);
        return false;
    }
    return writeExport(path, sweepCsv(a.sweep));
}

bool MainWindow::exportFirmwareHeader(const QString &path)
{
    const DesignAnalysis &a = m_model->analysis();
    if (!a.valid || !a.stroke.feasible) {
        showError(tr("Export failed"), tr("No feasible stroke to export: %1").arg(a.problem()));
        return false;
    }
    Result<QByteArray> header = firmwareHeader(documentToSave(), a.stroke);
    if (!header.ok()) {
        showError(tr("Export failed"), header.errorString());
        return false;
    }
    return writeExport(path, header.value());
}

bool MainWindow::exportCanvasPng(const QString &path)
{
    QString error;
    if (!m_canvas->exportPng(path, &error)) {
        showError(tr("Export failed"), error);
        return false;
    }
    return true;
}

bool MainWindow::exportCanvasSvg(const QString &path)
{
    QString error;
    if (!m_canvas->exportSvg(path, &error)) {
        showError(tr("Export failed"), error);
        return false;
    }
    return true;
}

bool MainWindow::exportPlotsPng(const QString &path)
{
    QImage image(m_plots->size() * 2, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    {
        QPainter painter(&image);
        painter.scale(2, 2);
        m_plots->render(&painter, QPoint(), QRegion(), QWidget::DrawChildren);
    }
    if (!image.save(path, "PNG")) {
        showError(tr("Export failed"), tr("Cannot write %1.").arg(path));
        return false;
    }
    return true;
}

void MainWindow::restoreSettings()
{
    restoreGeometry(settings::value(settings::kWindowGeometry).toByteArray());
    restoreState(settings::value(settings::kWindowState).toByteArray());
    for (QDockWidget *dock : m_designDocks)
        dock->setProperty("dextraWanted", !dock->isHidden());
    m_plots->setThreshold(settings::value(settings::kThreshold).toDouble());
    setAngleUnit(units::angleUnitFromName(settings::value(settings::kAngleUnit).toString()));
}

void MainWindow::saveSettings()
{
    // The dock layout is the Design workspace's: record it as shown there, not as hidden by
    // another workspace tab.
    m_workspaces->setCurrentWidget(m_canvas);
    settings::setValue(settings::kWindowGeometry, saveGeometry());
    settings::setValue(settings::kWindowState, saveState());
    settings::setValue(settings::kThreshold, m_plots->threshold());
}

} // namespace dextra
