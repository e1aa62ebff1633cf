// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "common/backgroundjob.h"

#include "dextra/design/provenance.h"
#include "dextra/fabrication/parts.h"

#include <QDialog>
#include <QObject>
#include <QWidget>

#include <functional>

class QMenu;
class QProgressDialog;

namespace dextra {

class DesignWorkspace;

/// The printable parts' outlines at true proportions (2D), or why they cannot be made.
class PartsPreview : public QWidget
{
    Q_OBJECT

public:
    explicit PartsPreview(QWidget *parent = nullptr);
    void setParts(const Result<fabrication::Parts> &parts);
    /// Empty when the parts can be made.
    QString problem() const { return m_problem; }
    QSize sizeHint() const override { return {520, 420}; }

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    std::optional<fabrication::Parts> m_parts;
    QString m_problem;
};

/**
 * File ▸ Export ▸ the parts (OpenSCAD, STL, DXF, SVG) and the models for other tools (MJCF, URDF,
 * ros2_control, LeRobot) of the open design, and the parts preview. Every file goes through the
 * same core functions as `dextra-cli export`; STL renders with openscad as a BackgroundJob behind
 * a progress dialog that can cancel it.
 */
class PartsExport : public QObject
{
    Q_OBJECT

public:
    using MessageSink = std::function<void(const QString &title, const QString &text)>;
    using SavePathQuestion = std::function<QString(const QString &title, const QString &filter)>;

    PartsExport(DesignWorkspace *workspace, QWidget *window, MessageSink showError, SavePathQuestion askPath);

    void addActions(QMenu *exportMenu);
    /// The formats written at once: scad, dxf, svg-parts, mjcf, urdf, ros2-control, lerobot.
    bool exportFile(const QString &format, const QString &path);
    /// Starts the STL render; stlFinished() reports. False when it cannot start (the parts
    /// cannot be made, a render is running).
    bool exportStl(const QString &path);
    bool stlRunning() const { return m_stl.isRunning(); }
    void setOpenScadProgram(const QString &program) { m_openScad = program; }
    /// The making parameters (servo horn and housing, wall, fillet, …); default PartOptions{}.
    void setPartOptions(const fabrication::PartOptions &options) { m_options = options; }
    PartsPreview *showPreview();

Q_SIGNALS:
    void stlFinished(bool ok, const QString &message);

private:
    Result<fabrication::Parts> currentParts() const;
    Provenance provenance() const;
    void interactive(const QString &format, const QString &title, const QString &filter);

    DesignWorkspace *m_workspace;
    QWidget *m_window;
    MessageSink m_showError;
    SavePathQuestion m_askPath;
    QString m_openScad = QStringLiteral("openscad");
    fabrication::PartOptions m_options;
    QDialog *m_previewDialog = nullptr;
    PartsPreview *m_preview = nullptr;
    QProgressDialog *m_progress = nullptr;
    QString m_stlPath;
    BackgroundJob<QByteArray> m_stl;
};

} // namespace dextra
