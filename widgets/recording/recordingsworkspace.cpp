// SPDX-License-Identifier: GPL-3.0-or-later
#include "recording/recordingsworkspace.h"

#include "recording/recordingplot.h"

#include "dextra/formats/file.h"
#include "dextra/design/designfile.h"

#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QImage>
#include <QInputDialog>
#include <QLineEdit>
#include <QLocale>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QPainter>
#include <QSaveFile>
#include <QSvgGenerator>
#include <QProgressBar>
#include <QPushButton>
#include <QSplitter>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace dextra {

namespace {

const QColor kColours[] = {QColor(31, 119, 180), QColor(214, 39, 40), QColor(44, 160, 44), QColor(148, 103, 189)};

/// A recording's column as a plot series, with the reader's block summary for drawing it whole.
RecordingPlot::Series columnSeries(const QString &name, const QColor &colour, const Recording &recording, int column)
{
    const std::size_t c = std::size_t(column);
    RecordingPlot::Series out{name, colour, recording.time(), std::span<const double>(recording.columns[c].values)};
    out.blocks = &recording.blocks[c];
    return out;
}

} // namespace

/// What is computed from all the rows of a recording, after it is shown.
struct Analysis
{
    std::vector<MeasuredTravel> travel;
    Result<AsBuiltReport> asBuilt{Error{}};
};

RecordingsWorkspace::RecordingsWorkspace(QWidget *parent)
    : QWidget(parent)
    , m_list(new QListWidget(this))
    , m_details(new QLabel(this))
    , m_progress(new QProgressBar(this))
    , m_cancel(new QPushButton(tr("Cancel"), this))
    , m_export(new QPushButton(tr("Export visible range…"), this))
    , m_exportCursors(new QPushButton(tr("Export between cursors…"), this))
    , m_exportImage(new QPushButton(tr("Export plots as image…"), this))
    , m_close(new QPushButton(tr("Close recording"), this))
    , m_showOnDesign(new QPushButton(tr("Show on design"), this))
    , m_clearFromDesign(new QPushButton(tr("Clear from design"), this))
    , m_suggest(new QPushButton(tr("Apply suggested calibration…"), this))
    , m_plotLayout(new QVBoxLayout)
    , m_overlayPlot(new RecordingPlot(this))
    , m_overlayEvent(new QComboBox(this))
    , m_overlayColumn(new QComboBox(this))
    , m_overlay(new QPushButton(tr("Overlay at event"), this))
{
    setObjectName(QStringLiteral("recordingsWorkspace"));
    m_list->setObjectName(QStringLiteral("recordingList"));
    m_details->setObjectName(QStringLiteral("recordingDetails"));
    m_details->setWordWrap(true);
    m_details->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_progress->setObjectName(QStringLiteral("recordingProgress"));
    m_progress->setRange(0, 1000);
    m_progress->hide();
    m_cancel->setObjectName(QStringLiteral("recordingCancel"));
    m_cancel->hide();
    m_export->setObjectName(QStringLiteral("recordingExport"));
    m_exportCursors->setObjectName(QStringLiteral("recordingExportCursors"));
    m_exportCursors->setToolTip(tr("Right-click a plot to place cursor A, again for cursor B; Escape removes them."));
    m_exportImage->setObjectName(QStringLiteral("recordingExportImage"));
    m_close->setObjectName(QStringLiteral("recordingClose"));
    m_showOnDesign->setObjectName(QStringLiteral("recordingShowOnDesign"));
    m_showOnDesign->setToolTip(tr("Draw each motor's measured lever range on the Design workspace's cos φ plot and "
                                  "canvas, beside the designed stroke"));
    m_clearFromDesign->setObjectName(QStringLiteral("recordingClearFromDesign"));
    m_suggest->setObjectName(QStringLiteral("recordingSuggestCalibration"));
    m_suggest->setToolTip(tr("The step_ref/θ_ref and soft limits that make this recording's measured motion match "
                             "the open design, applied to the design as one undoable edit"));
    auto *open = new QPushButton(tr("Open recording…"), this);
    open->setObjectName(QStringLiteral("recordingOpen"));

    auto *side = new QWidget(this);
    auto *sideLayout = new QVBoxLayout(side);
    sideLayout->setContentsMargins(0, 0, 0, 0);
    sideLayout->addWidget(open);
    sideLayout->addWidget(m_list, 1);
    sideLayout->addWidget(m_details);
    sideLayout->addWidget(m_progress);
    sideLayout->addWidget(m_cancel);
    sideLayout->addWidget(m_export);
    sideLayout->addWidget(m_exportCursors);
    sideLayout->addWidget(m_exportImage);
    sideLayout->addWidget(m_close);
    sideLayout->addWidget(m_showOnDesign);
    sideLayout->addWidget(m_clearFromDesign);
    sideLayout->addWidget(m_suggest);
    m_overlayEvent->setObjectName(QStringLiteral("overlayEvent"));
    m_overlayColumn->setObjectName(QStringLiteral("overlayColumn"));
    m_overlay->setObjectName(QStringLiteral("overlayButton"));
    m_overlay->setToolTip(tr("Every open recording's column around each occurrence of the event, aligned at it, "
                             "with the mean ± std over them (Fig. 9)"));
    sideLayout->addWidget(new QLabel(tr("Overlay of all open recordings:"), this));
    sideLayout->addWidget(m_overlayColumn);
    sideLayout->addWidget(m_overlayEvent);
    sideLayout->addWidget(m_overlay);

    auto *plots = new QWidget(this);
    plots->setLayout(m_plotLayout);
    for (int i = 0; i < 4; ++i) {
        auto *plot = new RecordingPlot(plots);
        plot->setObjectName(QStringLiteral("recordingPlot%1").arg(m_plots.size() + 1));
        m_plotLayout->addWidget(plot, 1);
        m_plots.push_back(plot);
    }
    // The overlay's time is since the event, not the recording's: not linked.
    m_overlayPlot->setObjectName(QStringLiteral("recordingOverlay"));
    m_overlayPlot->hide();
    m_plotLayout->addWidget(m_overlayPlot, 1);
    // Linked time axes: every plot follows the one the user zooms or pans.
    for (RecordingPlot *from : m_plots)
        for (RecordingPlot *to : m_plots)
            if (from != to) {
                connect(from, &RecordingPlot::viewChanged, to, &RecordingPlot::setView);
                connect(from, &RecordingPlot::cursorsChanged, to, &RecordingPlot::setCursors);
            }
    for (RecordingPlot *plot : m_plots)
        connect(plot, &RecordingPlot::annotationRequested, this, &RecordingsWorkspace::editAnnotation);

    auto *splitter = new QSplitter(this);
    splitter->addWidget(side);
    splitter->addWidget(plots);
    splitter->setStretchFactor(1, 1);
    auto *layout = new QHBoxLayout(this);
    layout->addWidget(splitter);

    connect(open, &QPushButton::clicked, this, &RecordingsWorkspace::openInteractive);
    connect(m_cancel, &QPushButton::clicked, this, &RecordingsWorkspace::cancelLoading);
    connect(m_export, &QPushButton::clicked, this, &RecordingsWorkspace::exportVisibleRangeInteractive);
    connect(m_exportCursors, &QPushButton::clicked, this, &RecordingsWorkspace::exportBetweenCursorsInteractive);
    connect(m_exportImage, &QPushButton::clicked, this, &RecordingsWorkspace::exportImageInteractive);
    connect(m_close, &QPushButton::clicked, this, &RecordingsWorkspace::closeCurrent);
    connect(m_showOnDesign, &QPushButton::clicked, this, [this] { holdAgainstDesign(currentIndex()); });
    connect(m_clearFromDesign, &QPushButton::clicked, this, [this] { holdAgainstDesign(-1); });
    connect(m_suggest, &QPushButton::clicked, this, &RecordingsWorkspace::suggestCalibration);
    connect(m_overlay, &QPushButton::clicked, this,
            [this] { showOverlay(m_overlayColumn->currentText(), m_overlayEvent->currentText()); });
    connect(m_list, &QListWidget::currentRowChanged, this, &RecordingsWorkspace::showCurrent);
    m_loader.onProgress([this](double fraction) { m_progress->setValue(int(fraction * 1000)); });
    m_loader.onFinished([this](Result<Recording> recording) { finishLoading(std::move(recording)); });

    m_messageSink = [this](const QString &title, const QString &text) { QMessageBox::warning(this, title, text); };
    m_openPath = [this](const QString &title, const QString &filter) {
        return QFileDialog::getOpenFileName(this, title, QString(), filter);
    };
    m_savePath = [this](const QString &title, const QString &filter) {
        return QFileDialog::getSaveFileName(this, title, QString(), filter);
    };
    m_textQuestion = [this](const QString &title, const QString &label, const QString &text) -> std::optional<QString> {
        bool ok = false;
        const QString answer = QInputDialog::getText(this, title, label, QLineEdit::Normal, text, &ok);
        return ok ? std::optional<QString>(answer) : std::nullopt;
    };
    m_confirm = [this](const QString &title, const QString &text) {
        return QMessageBox::question(this, title, text, QMessageBox::Apply | QMessageBox::Cancel, QMessageBox::Apply)
               == QMessageBox::Apply;
    };
    showCurrent();
}

bool RecordingsWorkspace::open(const QString &path)
{
    if (m_loader.isRunning()) {
        showError(tr("%1 is still loading.").arg(QFileInfo(m_loadingPath).fileName()));
        return false;
    }
    m_loadingPath = path;
    m_loader.start([path](auto &run) {
        LogReadOptions options;
        options.cancel = run.cancelFlag();
        options.progress = [&run](double fraction) { run.progress(fraction); };
        return readRecording(path, options);
    });
    m_progress->setValue(0);
    m_progress->show();
    m_cancel->show();
    Q_EMIT statusMessage(tr("Loading %1…").arg(QFileInfo(path).fileName()));
    return true;
}

void RecordingsWorkspace::finishLoading(Result<Recording> result)
{
    m_progress->hide();
    m_cancel->hide();
    if (!result) {
        showError(result.errorString());
        Q_EMIT failed(result.errorString());
        return;
    }
    auto recording = std::make_shared<const Recording>(std::move(result).value());
    Result<std::vector<Annotation>> notes = loadAnnotations(m_loadingPath);
    m_recordings.push_back(recording);
    m_annotations.push_back(notes ? notes.value() : std::vector<Annotation>{});
    m_annotationErrors.push_back(notes.errorString());
    m_asBuilt.push_back(Error{recording->format == Recording::Format::Log ? tr("still being computed") : tr("not a log")});
    m_travel.emplace_back();
    if (!notes)
        showError(tr("%1 (the recording opens without them; the file is left as it is)").arg(notes.errorString()));
    QString label = QFileInfo(m_loadingPath).fileName();
    if (recording->truncated || !recording->finished())
        label += tr(" (cut)");
    m_list->addItem(label);
    m_list->setCurrentRow(m_list->count() - 1);
    Q_EMIT statusMessage(tr("Opened %1: %n row(s)", nullptr, int(recording->rows)).arg(QFileInfo(m_loadingPath).fileName()));
    Q_EMIT opened(m_list->count() - 1);
    analyse(recording);
}

void RecordingsWorkspace::analyse(const std::shared_ptr<const Recording> &recording)
{
    // After the first picture: a flex fit sorts every sample, seconds for a 10⁷-row log. A job
    // of its own (several recordings can be analysed at once), a child until its report came.
    auto *job = new BackgroundJob<Analysis>(this);
    job->onFinished([this, job, recording](Result<Analysis> a) {
        job->deleteLater();
        const auto it = std::find(m_recordings.begin(), m_recordings.end(), recording);
        if (it == m_recordings.end())
            return; // closed meanwhile
        const std::size_t i = std::size_t(it - m_recordings.begin());
        if (a) {
            m_travel[i] = a->travel;
            m_asBuilt[i] = a->asBuilt;
        } else {
            m_asBuilt[i] = a.error();
        }
        if (int(i) == currentIndex()) {
            updateDesignButtons();
            showLogDetails();
        }
        Q_EMIT analysed(int(i));
    });
    job->start([recording](auto &) {
        Analysis a;
        if (recording->format != Recording::Format::Log) {
            a.asBuilt = Error{RecordingsWorkspace::tr("not a log")};
            return a;
        }
        a.travel = measureTravel(*recording);
        a.asBuilt = recording->design ? compareWithDesign(*recording, *recording->design)
                                      : Result<AsBuiltReport>(Error{RecordingsWorkspace::tr("no design in the header")});
        return a;
    });
}

int RecordingsWorkspace::currentIndex() const
{
    return m_list->currentRow();
}

void RecordingsWorkspace::setCurrentIndex(int index)
{
    m_list->setCurrentRow(index);
}

void RecordingsWorkspace::closeCurrent()
{
    const int row = m_list->currentRow();
    if (row < 0)
        return;
    // The plots point into the recording: take it out of them first.
    for (RecordingPlot *plot : m_plots)
        plot->setData({});
    delete m_list->takeItem(row);
    m_recordings.erase(m_recordings.begin() + row);
    m_annotations.erase(m_annotations.begin() + row);
    m_annotationErrors.erase(m_annotationErrors.begin() + row);
    m_asBuilt.erase(m_asBuilt.begin() + row);
    m_travel.erase(m_travel.begin() + row);
    if (m_held == row)
        holdAgainstDesign(-1);
    else if (m_held > row)
        --m_held;
    showCurrent();
}

void RecordingsWorkspace::showCurrent()
{
    const int row = m_list->currentRow();
    updateOverlayChoices();
    m_export->setEnabled(row >= 0);
    m_exportCursors->setEnabled(row >= 0);
    m_exportImage->setEnabled(row >= 0);
    m_close->setEnabled(row >= 0);
    updateDesignButtons();
    if (row < 0 || row >= count()) {
        for (RecordingPlot *plot : m_plots)
            plot->setData({});
        m_details->setText(tr("Open a log (Control ▸ Record or dextra-cli log) to look at it again."));
        return;
    }
    const Recording &r = *m_recordings[std::size_t(row)];
    std::vector<RecordingPlot::Marker> markers;
    for (const DataEvent &e : r.events)
        markers.push_back({e.time, e.text});
    if (r.format != Recording::Format::Log) {
        showResultTable(r, markers);
        return;
    }
    const QString timeTitle = tr("time (seconds)");
    const QString titles[] = {tr("Position (steps)"), tr("Lever angle θ_A (rad)"), tr("Load (0.1 % duty)"), tr("Flex sensor (mV)")};
    for (std::size_t i = 0; i < m_plots.size(); ++i)
        m_plots[i]->setAxisTitles(timeTitle, titles[i]);
    std::vector<RecordingPlot::Series> position, theta, load, flex;
    for (std::size_t i = 0; i < r.servos.size(); ++i) {
        const LoggedServo &s = r.servos[i];
        const QColor colour = kColours[i % std::size(kColours)];
        const QString name = tr("ID %1").arg(s.id);
        const auto series = [&](int column) { return columnSeries(name, colour, r, column); };
        position.push_back(series(s.position));
        if (s.theta >= 0)
            theta.push_back(series(s.theta));
        if (s.load >= 0)
            load.push_back(series(s.load));
    }
    if (r.flex1 >= 0)
        flex.push_back(columnSeries(tr("flex 1"), kColours[2], r, r.flex1));
    if (r.flex2 >= 0)
        flex.push_back(columnSeries(tr("flex 2"), kColours[3], r, r.flex2));
    const std::vector<RecordingPlot::Series> *seriesOf[] = {&position, &theta, &load, &flex};
    for (std::size_t i = 0; i < m_plots.size(); ++i) {
        m_plots[i]->setData(*seriesOf[i], markers);
        m_plots[i]->setVisible(!seriesOf[i]->empty());
    }
    showAnnotations();
    showLogDetails();
}

void RecordingsWorkspace::showLogDetails()
{
    const int row = m_list->currentRow();
    if (row < 0 || row >= count() || m_recordings[std::size_t(row)]->format != Recording::Format::Log)
        return;
    const Recording &r = *m_recordings[std::size_t(row)];
    QStringList lines;
    lines << tr("%n row(s)", nullptr, int(r.rows));
    if (r.rows > 1)
        lines << tr("%1 s at %2 Hz").arg(r.time().back() - r.time().front(), 0, 'f', 2)
                     .arg((r.rows - 1) / (r.time().back() - r.time().front()), 0, 'f', 1);
    for (const char *key : {"started_utc", "transport", "rate_hz", "scheduling"})
        if (r.header.contains(QLatin1String(key)))
            lines << QStringLiteral("%1: %2").arg(QLatin1String(key), r.header.value(QLatin1String(key)));
    lines << (r.design ? tr("design: in the header") : tr("design: none"));
    for (const LoggedServo &s : r.servos)
        lines << tr("ID %1: step_ref %2, θ_ref %3 rad, direction %4, limits %5…%6%7")
                     .arg(s.id)
                     .arg(s.calibration.stepRef)
                     .arg(s.calibration.thetaRef, 0, 'f', 4)
                     .arg(s.calibration.direction)
                     .arg(s.calibration.minStep)
                     .arg(s.calibration.maxStep)
                     .arg(s.defaultCalibration ? tr(" (default)") : QString());
    const Result<AsBuiltReport> &built = m_asBuilt[std::size_t(row)];
    if (built) {
        lines << tr("As built vs as designed (θ_A0 %1 … %2 rad):")
                     .arg(built->designed.thetaA0, 0, 'f', 3)
                     .arg(built->designed.thetaA0 + built->designed.deltaThetaA, 0, 'f', 3);
        for (const AsBuiltMotor &m : built->motors) {
            lines << tr("ID %1: measured %2 … %3 rad (steps %4 … %5); start offset %6 rad, stroke shortfall %7 rad, "
                        "over-flex used %8 rad%9")
                         .arg(m.id)
                         .arg(m.extension, 0, 'f', 3)
                         .arg(m.flexion, 0, 'f', 3)
                         .arg(m.extensionStep)
                         .arg(m.flexionStep)
                         .arg(m.startOffset, 0, 'f', 3)
                         .arg(m.strokeShortfall, 0, 'f', 3)
                         .arg(m.overFlexUsed, 0, 'f', 3)
                         .arg(m.stalledSeconds ? tr(", stalled on the palm %1 s").arg(*m.stalledSeconds, 0, 'f', 2) : QString());
            lines << (m.suggestedCalibration
                          ? tr("  suggested calibration: step_ref %1, θ_ref %2 rad, limits %3…%4")
                                .arg(m.suggestedCalibration->stepRef)
                                .arg(m.suggestedCalibration->thetaRef, 0, 'f', 4)
                                .arg(m.suggestedCalibration->minStep)
                                .arg(m.suggestedCalibration->maxStep)
                          : tr("  no suggested calibration: %1").arg(m.suggestionError));
            if (m.flexFit)
                lines << tr("  flex sensor (%1, monotone fit of %2 samples): %3 … %4 mV; finger moves from %5 mm of pull, "
                            "fully flexed at %6 mm (designed ΔL %7 mm): slack %8 mm, stretch %9 mm")
                             .arg(m.flexFit->channel == 0 ? QStringLiteral("flex1_mv") : QStringLiteral("flex2_mv"))
                             .arg(m.flexFit->samples)
                             .arg(m.flexFit->readingExtended, 0, 'f', 0)
                             .arg(m.flexFit->readingFlexed, 0, 'f', 0)
                             .arg(m.flexFit->onsetPull * 1e3, 0, 'f', 1)
                             .arg(m.flexFit->fullPull * 1e3, 0, 'f', 1)
                             .arg(m.flexFit->designedPull * 1e3, 0, 'f', 1)
                             .arg(m.flexFit->slack * 1e3, 0, 'f', 1)
                             .arg(m.flexFit->stretch * 1e3, 0, 'f', 1);
            else if (!m.flexFitError.isEmpty())
                lines << tr("  no flex fit: %1").arg(m.flexFitError);
        }
    } else if (r.design) {
        lines << tr("As built vs as designed: %1").arg(built.errorString());
    }
    if (const Result<AsBuiltReport> open = againstOpenDesign(row); open) {
        lines << tr("Against the open design (θ_A0 %1 … %2 rad):")
                     .arg(open->designed.thetaA0, 0, 'f', 3)
                     .arg(open->designed.thetaA0 + open->designed.deltaThetaA, 0, 'f', 3);
        for (const AsBuiltMotor &m : open->motors)
            lines << tr("ID %1: start offset %2 rad, stroke shortfall %3 rad, over-flex used %4 rad")
                         .arg(m.id)
                         .arg(m.startOffset, 0, 'f', 3)
                         .arg(m.strokeShortfall, 0, 'f', 3)
                         .arg(m.overFlexUsed, 0, 'f', 3);
    }
    if (r.truncated)
        lines << tr("The file ends inside a row (an unplug or a crash): loaded up to the last complete row.");
    else if (!r.finished())
        lines << tr("The file has no summary: the recording did not finish.");
    m_details->setText(lines.join(QLatin1Char('\n')));
}

void RecordingsWorkspace::showResultTable(const Recording &r, const std::vector<RecordingPlot::Marker> &markers)
{
    const auto series = [&](const char *column, const QString &name, int colour) {
        const int c = r.columnIndex(QLatin1String(column));
        return columnSeries(name, kColours[colour], r, c);
    };
    std::vector<RecordingPlot::Series> first, second;
    QStringList lines;
    if (r.format == Recording::Format::SpeedTest) {
        m_plots[0]->setAxisTitles(tr("time since the command (seconds)"), tr("Flex signal, mean over the trials (0 = extended, 1 = flexed)"));
        m_plots[1]->setAxisTitles(tr("time since the command (seconds)"), tr("Flex signal, standard deviation over the trials"));
        first = {series("flexion_mean", tr("flexion"), 0), series("extension_mean", tr("extension"), 1)};
        second = {series("flexion_std", tr("flexion"), 0), series("extension_std", tr("extension"), 1)};
        lines << tr("Speed test: %n trial(s)", nullptr, r.header.value(QStringLiteral("trials")).toInt());
        for (auto it = r.header.cbegin(); it != r.header.cend(); ++it)
            if (it.key().endsWith(QLatin1String("_ms")))
                lines << QStringLiteral("%1: %2").arg(it.key(), it.value());
        if (r.header.contains(QStringLiteral("outliers")))
            lines << tr("outliers: %1").arg(r.header.value(QStringLiteral("outliers")));
    } else {
        m_plots[0]->setAxisTitles(tr("received (seconds)"), tr("Latency (ms)"));
        m_plots[1]->setAxisTitles(tr("received (seconds)"), tr("Confidence (0…1)"));
        first = {series("to_command_ms", tr("to command"), 0), series("to_arrival_ms", tr("to arrival"), 1),
                 series("total_ms", tr("total"), 2)};
        second = {series("confidence", tr("confidence"), 3)};
        lines << tr("Play latency log: %n throw(s)", nullptr, int(r.rows));
        if (r.header.contains(QStringLiteral("comments")))
            lines << r.header.value(QStringLiteral("comments"));
    }
    m_plots[0]->setData(first, markers);
    m_plots[1]->setData(second, markers);
    for (std::size_t i = 0; i < m_plots.size(); ++i) {
        if (i >= 2)
            m_plots[i]->setData({});
        m_plots[i]->setVisible(i < 2);
    }
    showAnnotations();
    m_details->setText(lines.join(QLatin1Char('\n')));
}

bool RecordingsWorkspace::exportVisibleRange(const QString &path)
{
    return exportRange(path, m_plots.front()->viewStart(), m_plots.front()->viewEnd());
}

bool RecordingsWorkspace::exportBetweenCursors(const QString &path)
{
    const RecordingPlot *plot = m_plots.front();
    if (!plot->cursorA() || !plot->cursorB()) {
        showError(tr("Place two cursors first: right-click a plot for cursor A, again for cursor B."));
        return false;
    }
    return exportRange(path, std::min(*plot->cursorA(), *plot->cursorB()), std::max(*plot->cursorA(), *plot->cursorB()));
}

bool RecordingsWorkspace::exportImage(const QString &path)
{
    if (m_list->currentRow() < 0) {
        showError(tr("No recording is open."));
        return false;
    }
    std::vector<RecordingPlot *> shown;
    int height = 0, width = 0;
    std::vector<RecordingPlot *> candidates = m_plots;
    candidates.push_back(m_overlayPlot);
    for (RecordingPlot *plot : candidates)
        if (plot->isVisible()) {
            shown.push_back(plot);
            height += plot->height();
            width = std::max(width, plot->width());
        }
    QSaveFile file(path);
    if (shown.empty() || !file.open(QIODevice::WriteOnly)) {
        showError(tr("%1: cannot write: %2").arg(path, shown.empty() ? tr("no plot is shown") : file.errorString()));
        return false;
    }
    const auto paintAll = [&](QPainter &painter) {
        int y = 0;
        for (RecordingPlot *plot : shown) {
            plot->renderTo(painter, QRect(0, y, plot->width(), plot->height()));
            y += plot->height();
        }
    };
    bool written = false;
    if (path.endsWith(QLatin1String(".svg"), Qt::CaseInsensitive)) {
        QSvgGenerator svg;
        svg.setOutputDevice(&file);
        svg.setSize(QSize(width, height));
        svg.setViewBox(QRect(0, 0, width, height));
        svg.setTitle(QFileInfo(recording(m_list->currentRow()).path).fileName());
        QPainter painter;
        if (painter.begin(&svg)) {
            paintAll(painter);
            written = painter.end();
        }
    } else {
        QImage image(QSize(width, height) * 2, QImage::Format_ARGB32_Premultiplied);
        image.fill(Qt::white);
        QPainter painter(&image);
        painter.scale(2, 2);
        paintAll(painter);
        painter.end();
        written = image.save(&file, "PNG");
    }
    if (!written || !file.commit()) {
        file.cancelWriting();
        showError(tr("%1: cannot write: %2").arg(path, file.errorString()));
        return false;
    }
    Q_EMIT statusMessage(tr("Exported the plots to %1").arg(QFileInfo(path).fileName()));
    return true;
}

bool RecordingsWorkspace::exportRange(const QString &path, double t0, double t1)
{
    const int row = m_list->currentRow();
    if (row < 0 || m_plots.empty()) {
        showError(tr("No recording is open."));
        return false;
    }
    const Recording &r = *m_recordings[std::size_t(row)];
    const auto &time = r.time();
    const std::size_t first = std::size_t(std::lower_bound(time.begin(), time.end(), t0) - time.begin());
    const std::size_t last = std::size_t(std::upper_bound(time.begin() + qsizetype(first), time.end(), t1) - time.begin());
    const QByteArray csv = columnRangeCsv(r, first, last, QFileInfo(r.path).fileName(), t0, t1);
    if (Status s = writeFileAtomically(path, csv); !s) {
        showError(s.errorString());
        return false;
    }
    Q_EMIT statusMessage(tr("Exported %n row(s) to %1", nullptr, int(last - first)).arg(QFileInfo(path).fileName()));
    return true;
}

void RecordingsWorkspace::openInteractive()
{
    const QString path = m_openPath ? m_openPath(tr("Open recording"), tr("Dextra logs, speed tests, latency logs (*.csv);;All files (*)")) : QString();
    if (!path.isEmpty())
        open(path);
}

void RecordingsWorkspace::exportVisibleRangeInteractive()
{
    const QString path = m_savePath ? m_savePath(tr("Export visible range"), tr("CSV (*.csv)")) : QString();
    if (!path.isEmpty())
        exportVisibleRange(path);
}

void RecordingsWorkspace::updateOverlayChoices()
{
    const QString event = m_overlayEvent->currentText(), column = m_overlayColumn->currentText();
    QStringList events;
    for (const auto &r : m_recordings)
        for (const DataEvent &e : r->events)
            if (const QString key = eventKey(e.text); !events.contains(key))
                events << key;
    m_overlayEvent->clear();
    m_overlayEvent->addItems(events);
    m_overlayEvent->setCurrentText(event);
    m_overlayColumn->clear();
    const int row = m_list->currentRow();
    if (row >= 0 && row < count())
        for (std::size_t c = 1; c < recording(row).columns.size(); ++c)
            m_overlayColumn->addItem(recording(row).columns[c].name);
    m_overlayColumn->setCurrentText(column);
    m_overlay->setEnabled(!events.isEmpty() && m_overlayColumn->count() > 0);
}

bool RecordingsWorkspace::showOverlay(const QString &column, const QString &event)
{
    std::vector<const Recording *> with;
    for (const auto &r : m_recordings)
        if (r->columnIndex(column) >= 0)
            with.push_back(r.get());
    Result<AlignedOverlay> aligned = alignAtEvent(with, column, event, 0.05, 0.4, 0.001);
    if (!aligned) {
        showError(aligned.errorString());
        return false;
    }
    auto overlay = std::make_shared<const AlignedOverlay>(std::move(aligned.value()));
    const std::span<const double> time(overlay->time);
    std::vector<RecordingPlot::Series> series;
    for (const AlignedOverlay::Trace &trace : overlay->traces)
        series.push_back({trace.label, QColor(160, 160, 160), time, std::span<const double>(trace.values), Qt::SolidLine, 1});
    series.push_back({tr("mean"), QColor(0, 0, 0), time, std::span<const double>(overlay->mean), Qt::SolidLine, 2.5});
    series.push_back({tr("mean − std"), kColours[0], time, std::span<const double>(overlay->lower), Qt::DashLine, 1.5});
    series.push_back({tr("mean + std"), kColours[0], time, std::span<const double>(overlay->upper), Qt::DashLine, 1.5});
    m_overlayPlot->setData(std::move(series), {{0.0, event}});
    m_overlayPlot->setAxisTitles(tr("time since the event (seconds)"),
                                 tr("%1: %n trace(s), mean ± std", nullptr, int(overlay->traces.size())).arg(column));
    m_overlayData = std::move(overlay);
    m_overlayPlot->show();
    Q_EMIT statusMessage(tr("Overlaid %n occurrence(s) of %1", nullptr, int(m_overlayData->traces.size())).arg(event));
    return true;
}

void RecordingsWorkspace::showAnnotations()
{
    const int row = m_list->currentRow();
    std::vector<RecordingPlot::Marker> notes;
    if (row >= 0 && row < count())
        for (const Annotation &a : m_annotations[std::size_t(row)])
            notes.push_back({a.time, a.text});
    for (RecordingPlot *plot : m_plots)
        plot->setAnnotations(notes);
}

bool RecordingsWorkspace::setAnnotation(double time, const QString &text, int existing)
{
    const int row = m_list->currentRow();
    if (row < 0 || row >= count()) {
        showError(tr("No recording is open."));
        return false;
    }
    if (!m_annotationErrors[std::size_t(row)].isEmpty()) {
        showError(tr("The annotations file could not be read, so it is not overwritten: %1").arg(m_annotationErrors[std::size_t(row)]));
        return false;
    }
    const QString note = text.trimmed();
    if (note.size() > kMaxAnnotationLength) {
        showError(tr("annotation: %1 characters, at most %2").arg(note.size()).arg(kMaxAnnotationLength));
        return false;
    }
    std::vector<Annotation> notes = m_annotations[std::size_t(row)];
    if (existing >= 0 && existing < int(notes.size())) {
        if (note.isEmpty())
            notes.erase(notes.begin() + existing);
        else
            notes[std::size_t(existing)].text = note;
    } else if (!note.isEmpty()) {
        notes.push_back({time, note});
        std::stable_sort(notes.begin(), notes.end(), [](const Annotation &a, const Annotation &b) { return a.time < b.time; });
    } else {
        return false;
    }
    // Saved before it is shown: what the plot shows is what the file holds.
    if (Status s = saveAnnotations(recording(row).path, notes); !s) {
        showError(s.errorString());
        return false;
    }
    m_annotations[std::size_t(row)] = std::move(notes);
    showAnnotations();
    Q_EMIT statusMessage(tr("Annotations saved to %1").arg(QFileInfo(annotationsPath(recording(row).path)).fileName()));
    return true;
}

void RecordingsWorkspace::editAnnotation(double time, int existing)
{
    const int row = m_list->currentRow();
    if (row < 0 || row >= count() || !m_textQuestion)
        return;
    const std::vector<Annotation> &notes = m_annotations[std::size_t(row)];
    const bool editing = existing >= 0 && existing < int(notes.size());
    const std::optional<QString> text =
        m_textQuestion(editing ? tr("Edit annotation") : tr("Add annotation"),
                       editing ? tr("Note at %1 s (empty removes it):").arg(QLocale().toString(notes[std::size_t(existing)].time, 'f', 4))
                               : tr("Note at %1 s:").arg(QLocale().toString(time, 'f', 4)),
                       editing ? notes[std::size_t(existing)].text : QString());
    if (text)
        setAnnotation(time, *text, editing ? existing : -1);
}

void RecordingsWorkspace::exportBetweenCursorsInteractive()
{
    const QString path = m_savePath ? m_savePath(tr("Export between cursors"), tr("CSV (*.csv)")) : QString();
    if (!path.isEmpty())
        exportBetweenCursors(path);
}

void RecordingsWorkspace::exportImageInteractive()
{
    const QString path = m_savePath ? m_savePath(tr("Export plots as image"), tr("PNG image (*.png);;SVG drawing (*.svg)")) : QString();
    if (!path.isEmpty())
        exportImage(path);
}

void RecordingsWorkspace::showError(const QString &text)
{
    if (m_messageSink)
        m_messageSink(tr("Recording"), text);
}

void RecordingsWorkspace::setDesignStroke(const std::optional<Stroke> &stroke)
{
    m_designStroke = stroke && stroke->feasible ? stroke : std::nullopt;
    updateDesignButtons();
    // Not the plots (their zoom stays while the design is edited), and the text only when
    // seen: a drag in the Design workspace changes the stroke on every move.
    if (isVisible())
        showLogDetails();
}

Result<AsBuiltReport> RecordingsWorkspace::againstOpenDesign(int index) const
{
    if (index < 0 || index >= count())
        return Error{tr("No recording is open.")};
    if (!m_designStroke)
        return Error{tr("The open design has no feasible stroke to compare with.")};
    if (m_travel[std::size_t(index)].empty())
        return Error{tr("%1: no servo has an intact sample (or it is not a log)").arg(QFileInfo(recording(index).path).fileName())};
    return compareTravel(m_travel[std::size_t(index)], *m_designStroke);
}

void RecordingsWorkspace::holdAgainstDesign(int index)
{
    const int held = index >= 0 && index < count() && !m_travel[std::size_t(index)].empty() ? index : -1;
    if (held == m_held && held < 0)
        return;
    m_held = held;
    updateDesignButtons();
    if (held < 0) {
        Q_EMIT heldChanged(QString(), {});
        return;
    }
    Q_EMIT heldChanged(QFileInfo(recording(held).path).fileName(), m_travel[std::size_t(held)]);
    Q_EMIT statusMessage(tr("%1 is drawn on the design").arg(QFileInfo(recording(held).path).fileName()));
}

bool RecordingsWorkspace::suggestCalibration()
{
    const Result<AsBuiltReport> report = againstOpenDesign(currentIndex());
    if (!report) {
        showError(report.errorString());
        return false;
    }
    QList<MotorCalibration> calibrations;
    QStringList lines{tr("Calibration that maps %1's measured extension onto the design's θ_A0 = %2 rad:")
                          .arg(QFileInfo(recording(currentIndex()).path).fileName())
                          .arg(report->designed.thetaA0, 0, 'f', 4)};
    for (const AsBuiltMotor &m : report->motors) {
        if (!m.suggestedCalibration) { // e.g. a motor that did not move: its calibration stays
            lines << tr("ID %1: left as it is: %2").arg(m.id).arg(m.suggestionError);
            continue;
        }
        const MotorCalibration &c = *m.suggestedCalibration;
        calibrations.append(c);
        lines << tr("ID %1: step_ref %2, θ_ref %3 rad, direction %4, soft limits %5…%6 (measured steps %7 … %8)")
                     .arg(c.id)
                     .arg(c.stepRef)
                     .arg(c.thetaRef, 0, 'f', 4)
                     .arg(c.direction)
                     .arg(c.minStep)
                     .arg(c.maxStep)
                     .arg(m.extensionStep)
                     .arg(m.flexionStep);
    }
    if (calibrations.isEmpty()) {
        showError(lines.mid(1).join(QLatin1Char('\n')));
        return false;
    }
    lines << tr("Apply it to the design's motors (one step of Edit ▸ Undo)?");
    if (m_confirm && !m_confirm(tr("Apply suggested calibration"), lines.join(QLatin1Char('\n'))))
        return false;
    Q_EMIT calibrationSuggested(calibrations);
    return true;
}

void RecordingsWorkspace::updateDesignButtons()
{
    const int row = currentIndex();
    const bool log = row >= 0 && row < count() && !m_travel[std::size_t(row)].empty();
    m_showOnDesign->setEnabled(log && row != m_held);
    m_clearFromDesign->setEnabled(m_held >= 0);
    m_suggest->setEnabled(log && m_designStroke.has_value());
}

void RecordingsWorkspace::showEvent(QShowEvent *event)
{
    QWidget::showEvent(event);
    showLogDetails();
}

} // namespace dextra
