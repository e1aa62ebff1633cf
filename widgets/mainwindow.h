// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "units.h"

#include "dextra/core/designfile.h"
#include "dextra/core/designoptimizer.h"

#include <QMainWindow>
#include <QMessageBox>

#include <functional>
#include <vector>

class QAction;
class QActionGroup;
class QDockWidget;
class QLabel;
class QListWidget;
class QMenu;
class QTabWidget;

namespace dextra {

class AnalysisPlots;
class ComparePanel;
class DesignCanvas;
class DesignModel;
class OptimizeDialog;
class ParameterPanel;
class StrokePreview;

/**
 * The application window: the Design workspace (canvas in the centre; parameters, plots, stroke
 * preview, compare and optimisation history in docks that remember their layout) and room for
 * more workspaces as tabs (addWorkspace(): the Control workspace of issue #4 goes there).
 *
 * Dialogs that would block a test go through injectable sinks: setMessageSink() for errors,
 * setSaveQuestion() for "save changes?". GUI thread only.
 */
class MainWindow : public QMainWindow
{
    Q_OBJECT

public:
    /// Shows an error or warning to the user (default: a QMessageBox).
    using MessageSink = std::function<void(const QString &title, const QString &text)>;
    /// Asks whether to save unsaved changes: Save, Discard or Cancel (default: a QMessageBox).
    using SaveQuestion = std::function<QMessageBox::StandardButton(const QString &text)>;
    /// Asks for a file name to save to (default: QFileDialog); empty = cancelled.
    using SavePathQuestion = std::function<QString(const QString &title, const QString &filter)>;

    explicit MainWindow(QWidget *parent = nullptr);
    ~MainWindow() override;

    /// Adds a workspace tab next to Design (e.g. dextra::ControlWorkspace). Takes ownership.
    int addWorkspace(QWidget *workspace, const QString &title);
    QTabWidget *workspaces() const { return m_workspaces; }

    DesignModel *model() const { return m_model; }
    DesignCanvas *canvas() const { return m_canvas; }
    ParameterPanel *parameterPanel() const { return m_panel; }
    AnalysisPlots *plots() const { return m_plots; }
    StrokePreview *strokePreview() const { return m_preview; }
    ComparePanel *comparePanel() const { return m_compare; }
    OptimizeDialog *optimizeDialog();
    QListWidget *historyList() const { return m_history; }
    const std::vector<DesignOptimizationResult> &history() const { return m_results; }

    void setMessageSink(MessageSink sink) { m_messageSink = std::move(sink); }
    void setSaveQuestion(SaveQuestion question) { m_saveQuestion = std::move(question); }
    void setSavePathQuestion(SavePathQuestion question) { m_savePathQuestion = std::move(question); }

    /// Replaces the document (used by main() and New); clears the undo history.
    void setDocument(const DesignDocument &doc, const QString &path = {});
    /// Opens a design file. On error the core's message goes to the message sink and the
    /// current design stays as it was. Does not ask about unsaved changes (openFileInteractive does).
    bool openFile(const QString &path);
    bool saveTo(const QString &path);
    /// The document as it would be saved (the Studio's start angle in its own section).
    DesignDocument documentToSave() const;

    bool exportTrajectoryCsv(const QString &path);
    bool exportSweepCsv(const QString &path);
    bool exportFirmwareHeader(const QString &path);
    bool exportCanvasPng(const QString &path);
    bool exportCanvasSvg(const QString &path);
    bool exportPlotsPng(const QString &path);

    /// Applies an optimisation result as one undo step.
    void applyOptimization(const DesignOptimizationResult &result);
    void setAngleUnit(AngleUnit unit);
    AngleUnit angleUnit() const { return m_unit; }

    QLabel *pointerLabel() const { return m_pointerLabel; }
    QLabel *cosPhiLabel() const { return m_cosPhiLabel; }
    QLabel *strokeLabel() const { return m_strokeLabel; }
    QLabel *costLabel() const { return m_costLabel; }

public Q_SLOTS:
    void newDocument();
    void openFileInteractive();
    bool save();
    bool saveAs();
    void showOptimizeDialog();

protected:
    void closeEvent(QCloseEvent *event) override;
    void dragEnterEvent(QDragEnterEvent *event) override;
    void dropEvent(QDropEvent *event) override;

private:
    void createActions();
    void createDocks();
    void updateTitle();
    void updateStatus();
    void updateRecentMenu();
    void addToHistory(const DesignOptimizationResult &result);
    bool maybeSave();
    bool writeExport(const QString &path, const QByteArray &bytes);
    void exportInteractive(const QString &title, const QString &filter, bool (MainWindow::*fn)(const QString &));
    QString askSavePath(const QString &title, const QString &filter);
    void showError(const QString &title, const QString &text);
    void restoreSettings();
    void saveSettings();

    DesignModel *m_model;
    QTabWidget *m_workspaces;
    DesignCanvas *m_canvas;
    ParameterPanel *m_panel;
    AnalysisPlots *m_plots;
    StrokePreview *m_preview;
    ComparePanel *m_compare;
    QListWidget *m_history;
    OptimizeDialog *m_optimize = nullptr;
    std::vector<DesignOptimizationResult> m_results;
    std::vector<QDockWidget *> m_designDocks;
    QMenu *m_recentMenu = nullptr;
    QMenu *m_viewMenu = nullptr;
    QActionGroup *m_unitGroup = nullptr;
    AngleUnit m_unit = AngleUnit::Degrees;

    QLabel *m_pointerLabel;
    QLabel *m_cosPhiLabel;
    QLabel *m_strokeLabel;
    QLabel *m_costLabel;

    MessageSink m_messageSink;
    SaveQuestion m_saveQuestion;
    SavePathQuestion m_savePathQuestion;
};

} // namespace dextra
