// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "common/backgroundjob.h"

#include "dextra/recording/analysis.h"
#include "dextra/formats/annotations.h"
#include "dextra/recording/recording.h"
#include "recording/recordingplot.h"

#include <QList>
#include <QWidget>

#include <functional>
#include <memory>
#include <optional>
#include <vector>

class QComboBox;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QVBoxLayout;

namespace dextra {

/**
 * The Recordings workspace: logs opened again. Each open recording is an entry of the list with
 * its header (date, transport, rate, design, calibration); the selected one is drawn in plots
 * with linked time axes (position, lever angle, and load and flex where logged), its events as
 * markers. Files load as a BackgroundJob with progress and Cancel; a foreign or damaged file is
 * refused with the reader's one-line reason, and a cut one says so. Ctrl+click on a plot adds
 * an annotation (Ctrl+click on one edits it; an empty text removes it); they are saved beside
 * the recording at once (annotations.h) and shown again when it is opened. GUI thread only.
 */
class RecordingsWorkspace : public QWidget
{
    Q_OBJECT

public:
    using MessageSink = std::function<void(const QString &title, const QString &text)>;
    using PathQuestion = std::function<QString(const QString &title, const QString &filter)>;
    /// Asks for a text (initially `text`); nullopt when the user cancels.
    using TextQuestion = std::function<std::optional<QString>(const QString &title, const QString &label, const QString &text)>;
    /// Asks to go ahead with what `text` describes; true to go ahead.
    using Confirmation = std::function<bool(const QString &title, const QString &text)>;

    explicit RecordingsWorkspace(QWidget *parent = nullptr);

    /// Starts loading `path` (one at a time: refused while another loads).
    bool open(const QString &path);
    bool isLoading() const { return m_loader.isRunning(); }
    void cancelLoading() { m_loader.cancel(); }

    int count() const { return int(m_recordings.size()); }
    const Recording &recording(int index) const { return *m_recordings[std::size_t(index)]; }
    int currentIndex() const;
    void setCurrentIndex(int index);
    void closeCurrent();

    QListWidget *list() const { return m_list; }
    QLabel *details() const { return m_details; }
    QProgressBar *progressBar() const { return m_progress; }
    QPushButton *cancelButton() const { return m_cancel; }
    const std::vector<RecordingPlot *> &plots() const { return m_plots; }
    /// As built vs as designed for a recording whose header holds its design (compare-log's
    /// report); the error says why there is none (no design in the header, no feasible stroke).
    const Result<AsBuiltReport> &asBuilt(int index) const { return m_asBuilt[std::size_t(index)]; }
    /// Traces of every open recording aligned at an event, with their mean ± std band.
    RecordingPlot *overlayPlot() const { return m_overlayPlot; }
    QComboBox *overlayEventBox() const { return m_overlayEvent; }
    QComboBox *overlayColumnBox() const { return m_overlayColumn; }
    /// Overlays `column` of every open recording that has it around each `event` (−0.05 …
    /// +0.4 s at 1 ms, the speed test's window); false after telling the message sink.
    bool showOverlay(const QString &column, const QString &event);

    /// Writes the selected recording's rows inside the plots' visible time range as CSV (the
    /// log's own columns, lost samples as empty fields). False after telling the message sink.
    bool exportVisibleRange(const QString &path);
    /// The same for the rows between the two cursors (an error without both).
    bool exportBetweenCursors(const QString &path);
    /// The visible plots, one above the other, as on screen: SVG for a .svg path, else PNG
    /// (twice the screen's resolution). Written atomically.
    bool exportImage(const QString &path);

    /// Each motor's measured lever travel in recording `index` (measureTravel(), on a worker
    /// thread after the recording is shown: empty until analysed()).
    const std::vector<MeasuredTravel> &travel(int index) const { return m_travel[std::size_t(index)]; }
    /**
     * The open design's shown stroke (the Design workspace's θ_A0 … θ_A0 + Δθ_A), which
     * "Show on design" and "Apply suggested calibration" hold the recordings against; none
     * while the design has no feasible stroke.
     */
    void setDesignStroke(const std::optional<Stroke> &stroke);
    /// compare-log's report of recording `index` against that stroke (compareTravel()).
    Result<AsBuiltReport> againstOpenDesign(int index) const;
    /// The recording held against the open design (−1: none).
    int heldIndex() const { return m_held; }
    /// Holds recording `index` against the open design (heldChanged()), −1 lets it go.
    void holdAgainstDesign(int index);
    /**
     * The calibration that makes the selected recording's measured motion match the open
     * design (compareTravel()'s suggestion per motor: its measured extension step at θ_A0,
     * soft limits around the measured travel), offered through the confirmation; on yes,
     * calibrationSuggested() with the motors that have one (one that barely moved keeps its
     * calibration, and the confirmation says why). False (after telling the sink) when no
     * motor has one.
     */
    bool suggestCalibration();
    QPushButton *showOnDesignButton() const { return m_showOnDesign; }
    QPushButton *clearFromDesignButton() const { return m_clearFromDesign; }
    QPushButton *suggestCalibrationButton() const { return m_suggest; }

    void setMessageSink(MessageSink sink) { m_messageSink = std::move(sink); }
    void setConfirmation(Confirmation c) { m_confirm = std::move(c); }
    void setOpenPathQuestion(PathQuestion q) { m_openPath = std::move(q); }
    void setSavePathQuestion(PathQuestion q) { m_savePath = std::move(q); }
    void setTextQuestion(TextQuestion q) { m_textQuestion = std::move(q); }

    const std::vector<Annotation> &annotations(int index) const { return m_annotations[std::size_t(index)]; }
    /// Adds a note at `time` to the selected recording, or with `existing` ≥ 0 replaces that
    /// one's text (an empty text removes it), and saves them. False after telling the sink.
    bool setAnnotation(double time, const QString &text, int existing = -1);

public Q_SLOTS:
    void openInteractive();
    void exportVisibleRangeInteractive();
    void exportBetweenCursorsInteractive();
    void exportImageInteractive();

Q_SIGNALS:
    void opened(int index);
    /// The travel and as-built report of recording `index` are ready (they are computed on a
    /// worker thread after it is shown).
    void analysed(int index);
    void failed(const QString &message);
    void statusMessage(const QString &text);
    /// The recording held against the design changed: its name and measured travel, or an
    /// empty name and no travel when none is held any more.
    void heldChanged(const QString &name, const std::vector<MeasuredTravel> &travel);
    /// The user accepted the suggested calibration: one entry per motor of the recording.
    void calibrationSuggested(const QList<MotorCalibration> &calibrations);

protected:
    void showEvent(QShowEvent *event) override;

private:
    void finishLoading(Result<Recording> result);
    void showCurrent();
    /// A speed test's band or a Play latency log's throws, in the first two plots.
    void showResultTable(const Recording &recording, const std::vector<RecordingPlot::Marker> &markers);
    void showError(const QString &text);
    bool exportRange(const QString &path, double t0, double t1);
    void editAnnotation(double time, int existing);
    void updateOverlayChoices();
    void showAnnotations();
    void updateDesignButtons();
    void analyse(const std::shared_ptr<const Recording> &recording);
    /// The selected log's header, as-built report and cut state in the details label.
    void showLogDetails();

    QListWidget *m_list;
    QLabel *m_details;
    QProgressBar *m_progress;
    QPushButton *m_cancel;
    QPushButton *m_export;
    QPushButton *m_exportCursors;
    QPushButton *m_exportImage;
    QPushButton *m_close;
    QPushButton *m_showOnDesign;
    QPushButton *m_clearFromDesign;
    QPushButton *m_suggest;
    std::optional<Stroke> m_designStroke;
    int m_held = -1;
    QVBoxLayout *m_plotLayout;
    std::vector<RecordingPlot *> m_plots;
    RecordingPlot *m_overlayPlot;
    QComboBox *m_overlayEvent;
    QComboBox *m_overlayColumn;
    QPushButton *m_overlay;
    std::shared_ptr<const AlignedOverlay> m_overlayData; ///< what the overlay plot points into
    std::vector<std::shared_ptr<const Recording>> m_recordings;
    std::vector<std::vector<Annotation>> m_annotations;     ///< per recording
    std::vector<QString> m_annotationErrors;                 ///< why its file could not be read
    std::vector<Result<AsBuiltReport>> m_asBuilt;            ///< per recording
    std::vector<std::vector<MeasuredTravel>> m_travel;       ///< per recording

    QString m_loadingPath;
    BackgroundJob<Recording, double> m_loader; ///< progress: the fraction of the file read

    MessageSink m_messageSink;
    PathQuestion m_openPath;
    PathQuestion m_savePath;
    TextQuestion m_textQuestion;
    Confirmation m_confirm;
};

} // namespace dextra
