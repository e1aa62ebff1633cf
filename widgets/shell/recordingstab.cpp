// SPDX-License-Identifier: GPL-3.0-or-later
#include "shell/recordingstab.h"

#include "design/analysisplots.h"
#include "design/designcanvas.h"
#include "design/designmodel.h"
#include "design/designworkspace.h"
#include "recording/recordingsworkspace.h"
#include "shell/mainwindow.h"

#include <QAction>
#include <QMenu>
#include <QStatusBar>
#include <QTabWidget>

#include <algorithm>
#include <optional>
#include <vector>

namespace dextra {

RecordingsWorkspace *installRecordingsWorkspace(MainWindow &window)
{
    auto *recordings = new RecordingsWorkspace;
    window.addWorkspace(recordings, MainWindow::tr("Recordings"));
    const auto show = [&window, recordings] { window.workspaces()->setCurrentWidget(recordings); };

    // After the design's own Open entries, before Save.
    QMenu *file = window.fileMenu();
    QAction *before = nullptr;
    const QList<QAction *> actions = file->actions();
    for (qsizetype i = 0; i + 1 < actions.size(); ++i)
        if (actions[i]->menu() && !before) // "Open Recent"
            before = actions[i + 1];
    auto *open = new QAction(MainWindow::tr("Open r&ecording…"), &window);
    open->setObjectName(QStringLiteral("openRecordingAction"));
    file->insertAction(before, open);
    QObject::connect(open, &QAction::triggered, recordings, [show, recordings] {
        show();
        recordings->openInteractive();
    });
    window.setDropHandler(QStringLiteral("csv"), [show, recordings](const QString &path) {
        show();
        recordings->open(path);
    });
    QObject::connect(recordings, &RecordingsWorkspace::statusMessage, &window,
                     [&window](const QString &text) { window.statusBar()->showMessage(text, 8000); });

    // As built vs as designed: the open design's shown stroke is what recordings are held
    // against; the held one's measured ranges are drawn on its cos φ plot and canvas.
    DesignWorkspace *design = window.design();
    DesignModel *model = design->model();
    const auto syncStroke = [model, recordings] {
        const DesignAnalysis &a = model->analysis();
        recordings->setDesignStroke(a.valid && a.stroke.feasible ? std::optional<Stroke>(a.stroke) : std::nullopt);
    };
    QObject::connect(model, &DesignModel::analysisChanged, recordings, syncStroke);
    syncStroke();
    QObject::connect(recordings, &RecordingsWorkspace::heldChanged, design,
                     [design](const QString &name, const std::vector<MeasuredTravel> &travel) {
                         std::vector<MeasuredStroke> strokes;
                         for (const MeasuredTravel &t : travel)
                             if (int(strokes.size()) < kMaxMeasuredStrokes)
                                 strokes.push_back({MainWindow::tr("ID %1, %2").arg(t.id).arg(name), t.extension, t.flexion});
                         design->canvas()->setMeasuredStrokes(strokes);
                         design->plots()->setMeasuredStrokes(strokes);
                     });
    // The suggestion replaces the calibration of the motors with the recording's servo ids (and
    // adds the ones the design has none for), as one undoable edit.
    QObject::connect(recordings, &RecordingsWorkspace::calibrationSuggested, model,
                     [model](const QList<MotorCalibration> &calibrations) {
                         DesignState next = model->state();
                         std::vector<MotorCalibration> &motors = next.document.motors;
                         for (const MotorCalibration &c : calibrations) {
                             const auto same = std::find_if(motors.begin(), motors.end(),
                                                            [&c](const MotorCalibration &m) { return m.id == c.id; });
                             if (same != motors.end())
                                 *same = c;
                             else
                                 motors.push_back(c);
                         }
                         model->apply(next, MainWindow::tr("Apply suggested calibration"));
                     });
    return recordings;
}

} // namespace dextra
