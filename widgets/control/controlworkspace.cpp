// SPDX-License-Identifier: GPL-3.0-or-later
#include "control/controlworkspace.h"

#include "control/backuppanel.h"
#include "control/busmonitorpanel.h"
#include "control/calibrationpanel.h"
#include "control/calibrationwizard.h"
#include "control/controltablepanel.h"
#include "control/healthpanel.h"
#include "control/servopanel.h"
#include "control/speedtestpanel.h"
#include "recording/recordingplot.h"

#include "dextra/bus/busworker.h"
#include "dextra/bus/controltable.h"
#include "dextra/bus/handconnection.h"
#include "dextra/sim/link.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QShortcut>
#include <QSpinBox>
#include <QTabWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <iterator>

namespace dextra {

namespace {

const QString kPortKey = QStringLiteral("control/port");
const QString kBaudKey = QStringLiteral("control/baud");
const QString kTabKey = QStringLiteral("control/tab");
const QString kSim = QStringLiteral("sim");
constexpr double kPlotWindow = 5.0;  ///< s of history shown
constexpr double kKeep = 12.0;       ///< s of history kept

} // namespace

ControlWorkspace::ControlWorkspace(HandConnection *hand, QWidget *parent)
    : QWidget(parent)
    , m_hand(hand ? hand : new HandConnection(sim::linkFactory(SimTransport::Clock::RealTime), this))
    , m_plotTimer(new QTimer(this))
{
    setObjectName(QStringLiteral("controlWorkspace"));
    setFocusPolicy(Qt::StrongFocus);
    for (int i = 0; i < 2; ++i)
        m_calibrations << MotorCalibration::defaultFor(i);
    buildUi();
    for (int i = 0; i < 2; ++i) {
        const FirmwarePositions fw = firmwarePositions(i);
        setStrokeSteps(i, fw.extension, fw.flexion);
    }
    setCalibrations(m_calibrations);

    BusWorker *w = m_hand->worker();
    connect(w, &BusWorker::connected, this, &ControlWorkspace::onConnected);
    connect(w, &BusWorker::disconnected, this, &ControlWorkspace::onDisconnected);
    connect(w, &BusWorker::servosFound, this, &ControlWorkspace::onServosFound);
    connect(w, &BusWorker::samples, this, &ControlWorkspace::onSamples);
    connect(w, &BusWorker::countersChanged, this, &ControlWorkspace::onCounters);
    connect(w, &BusWorker::commandFailed, this, &ControlWorkspace::say);
    connect(w, &BusWorker::info, this, &ControlWorkspace::say);
    connect(w, &BusWorker::alarmRaised, this, [this](const Alarm &a) {
        if (a.kind != AlarmKind::Protection) // what the protection did comes as info()
            say(tr("Alarm: %1").arg(a.text));
    });
    connect(w, &BusWorker::alarmsChanged, this, [this](const QList<Alarm> &alarms) {
        m_health->showAlarms(alarms);
        for (ServoPanel *p : m_panels) {
            QList<Alarm> mine;
            for (const Alarm &a : alarms)
                if (a.id == p->id())
                    mine << a;
            p->showAlarms(mine);
        }
    });
    connect(m_health, &HealthPanel::acknowledgeRequested, this, [this](int id, AlarmKind kind) {
        onBus(BusPriority::Safety, [id, kind](BusSession &s) { s.acknowledgeAlarm(id, kind); });
    });
    connect(m_health, &HealthPanel::acknowledgeAllRequested, this, [this] {
        onBus(BusPriority::Safety, [](BusSession &s) { s.acknowledgeAllAlarms(); });
    });
    connect(m_health, &HealthPanel::guardChanged, this, [this](const HealthThresholds &h, const ProtectionOptions &p) {
        onBus(BusPriority::Safety, [h, p](BusSession &s) { s.setGuard(h, p); });
    });
    for (ServoPanel *p : m_panels)
        connect(p, &ServoPanel::acknowledgeRequested, this, [this](int id) {
            onBus(BusPriority::Safety, [id](BusSession &s) {
                for (const Alarm &a : s.guard().alarms())
                    if (a.id == id)
                        s.acknowledgeAlarm(a.id, a.kind);
            });
        });
    connect(w, &BusWorker::emergencyStopDone, this, [this](bool confirmed, const QString &text) {
        say(text);
        refreshMotionControls();
        if (!confirmed)
            m_status->setStyleSheet(QStringLiteral("color: #c62828; font-weight: bold;"));
    });
    connect(w, &BusWorker::registerRead, m_table, &ControlTablePanel::showValue);
    connect(w, &BusWorker::baudChanged, this, [this](int baud) {
        m_baud->setCurrentIndex(std::max(0, m_baud->findData(baud)));
        QSettings().setValue(kBaudKey, baud);
    });
    connect(w, &BusWorker::speedTestProgress, this, [this](int done, int total) { m_speedTest->setProgress(done, total); });
    connect(w, &BusWorker::speedTestDone, this, [this](const SpeedTestResult &r) {
        m_speedTest->showResult(r);
        refreshMotionControls();
        restartPolling({});
    });
    connect(w, &BusWorker::commandFailed, this, [this](const QString &) {
        if (m_connected && !m_ids.isEmpty())
            refreshMotionControls();
    });
    connect(w, &BusWorker::pollingChanged, this, [this](bool running) {
        m_record->setText(running && m_recording ? tr("Stop recording") : tr("Record CSV…"));
    });
    m_plotTimer->setInterval(40);
    connect(m_plotTimer, &QTimer::timeout, this, &ControlWorkspace::refreshPlot);
    m_plotTimer->start();
}

ControlWorkspace::~ControlWorkspace() = default; // an own HandConnection (a child) disconnects and joins

void ControlWorkspace::onBus(BusPriority priority, std::function<void(BusSession &)> job)
{
    m_hand->submit(priority, std::move(job), QStringLiteral("control"));
}

void ControlWorkspace::buildUi()
{
    m_port = new QComboBox;
    m_port->setEditable(true);
    m_port->setObjectName(QStringLiteral("port"));
    m_port->setToolTip(tr("A serial port (the bus adapter), a dextra-sim pseudo-terminal, or the simulated hand"));
    auto *refresh = new QPushButton(tr("Refresh"));
    connect(refresh, &QPushButton::clicked, this, &ControlWorkspace::refreshPorts);
    m_baud = new QComboBox;
    m_baud->setObjectName(QStringLiteral("baud"));
    for (int i = 0; i < sts::kBaudIndexCount; ++i)
        m_baud->addItem(QString::number(sts::baudForIndex(i)), sts::baudForIndex(i));
    m_baud->setCurrentIndex(std::max(0, m_baud->findData(QSettings().value(kBaudKey, sts::kDefaultBaud).toInt())));
    m_connect = new QPushButton(tr("Connect"));
    m_connect->setObjectName(QStringLiteral("connect"));
    connect(m_connect, &QPushButton::clicked, this, &ControlWorkspace::toggleConnection);
    m_scan = new QPushButton(tr("Scan"));
    m_scan->setObjectName(QStringLiteral("scan"));
    m_scanAllBauds = new QCheckBox(tr("every baud rate"));
    m_scanAllBauds->setObjectName(QStringLiteral("scanAllBauds"));
    m_scanAllBauds->setToolTip(tr("Try all eight Feetech rates (1 M … 38400 baud), about 6 s, and stay at the one "
                                  "where the servos answer"));
    connect(m_scan, &QPushButton::clicked, this, [this] {
        m_scanRange = tr("IDs 0–253");
        if (m_scanAllBauds->isChecked()) {
            m_scanRange = tr("IDs 0–253 at any baud rate");
            onBus(BusPriority::Scan, [](BusSession &s) { s.stopPolling(); s.scanAllBauds(0, sts::kMaxId); });
        } else {
            onBus(BusPriority::Scan, [](BusSession &s) { s.stopPolling(); s.scan(0, sts::kMaxId); });
        }
    });
    m_stop = new QPushButton(tr("EMERGENCY STOP (Esc)"));
    m_stop->setObjectName(QStringLiteral("emergencyStop"));
    m_stop->setToolTip(tr("Torque off on every servo"));
    m_stop->setStyleSheet(QStringLiteral("QPushButton { background: #c62828; color: white; font-weight: bold; "
                                         "padding: 10px 18px; }"));
    m_stop->setFocusPolicy(Qt::NoFocus);
    connect(m_stop, &QPushButton::clicked, this, &ControlWorkspace::emergencyStop);
    m_resume = new QPushButton(tr("Resume"));
    m_resume->setToolTip(tr("Allow goals and torque again after an emergency stop"));
    m_resume->setObjectName(QStringLiteral("resume"));
    m_resume->setEnabled(false);
    connect(m_resume, &QPushButton::clicked, this, &ControlWorkspace::resume);
    m_stopBanner = new QLabel(tr("EMERGENCY STOP — torque is off on every servo. Nothing moves until you press Resume."));
    m_stopBanner->setObjectName(QStringLiteral("emergencyStopBanner"));
    m_stopBanner->setAlignment(Qt::AlignCenter);
    m_stopBanner->setWordWrap(true);
    m_stopBanner->setStyleSheet(QStringLiteral("QLabel { background: #c62828; color: white; font-weight: bold; "
                                               "padding: 8px; }"));
    m_stopBanner->hide();
    auto *escape = new QShortcut(QKeySequence(Qt::Key_Escape), this);
    escape->setContext(Qt::WidgetWithChildrenShortcut);
    connect(escape, &QShortcut::activated, this, &ControlWorkspace::emergencyStop);

    auto *top = new QHBoxLayout;
    top->addWidget(new QLabel(tr("Port")));
    top->addWidget(m_port, 1);
    top->addWidget(refresh);
    top->addWidget(new QLabel(tr("Baud")));
    top->addWidget(m_baud);
    top->addWidget(m_connect);
    top->addWidget(m_scan);
    top->addWidget(m_scanAllBauds);
    auto *wizard = new QPushButton(tr("Calibration wizard…"));
    wizard->setObjectName(QStringLiteral("openCalibrationWizard"));
    wizard->setToolTip(tr("IDs, mid-point, extension and flexion, direction and limits, step by step"));
    connect(wizard, &QPushButton::clicked, this, &ControlWorkspace::openCalibrationWizard);
    top->addWidget(wizard);
    top->addStretch();
    top->addWidget(m_resume);
    top->addWidget(m_stop);

    auto *panels = new QHBoxLayout;
    for (int i = 0; i < 2; ++i) {
        m_panels[i] = new ServoPanel(i);
        connect(m_panels[i], &ServoPanel::goalRequested, this, &ControlWorkspace::sendGoal);
        connect(m_panels[i], &ServoPanel::jogRequested, this, &ControlWorkspace::sendJog);
        connect(m_panels[i], &ServoPanel::torqueRequested, this, [this](int id, bool on) {
            onBus(BusPriority::Safety, [id, on](BusSession &s) { s.setTorque(id, on); });
        });
        panels->addWidget(m_panels[i]);
    }

    m_speed = new QSpinBox;
    m_speed->setRange(0, 4000);
    m_speed->setSuffix(tr(" steps/s"));
    m_speed->setSpecialValueText(tr("maximum"));
    m_acceleration = new QSpinBox;
    m_acceleration->setRange(0, 254);
    m_acceleration->setSpecialValueText(tr("maximum"));
    m_acceleration->setToolTip(tr("Register 41: 100 steps/s² per count; 0 = the servo's maximum"));
    m_jogStep = new QComboBox;
    for (int s : {1, 10, 50, 100})
        m_jogStep->addItem(tr("%n step(s)", nullptr, s), s);
    m_jogStep->setCurrentIndex(1);
    m_jogStep->setToolTip(tr("Arrow keys: ←/→ jog the selected motor, ↑/↓ select motor 1/2"));
    auto *motion = new QHBoxLayout;
    motion->addWidget(new QLabel(tr("Speed")));
    motion->addWidget(m_speed);
    motion->addWidget(new QLabel(tr("Acceleration")));
    motion->addWidget(m_acceleration);
    motion->addWidget(new QLabel(tr("Arrow-key step")));
    motion->addWidget(m_jogStep);
    motion->addStretch();
    const struct { QString text; void (ControlWorkspace::*slot)(); } gestures[] = {
        {tr("Rock"), &ControlWorkspace::rock}, {tr("Paper"), &ControlWorkspace::paper}, {tr("Scissors"), &ControlWorkspace::scissors}};
    for (const auto &g : gestures) {
        auto *b = new QPushButton(g.text);
        b->setFocusPolicy(Qt::NoFocus);
        connect(b, &QPushButton::clicked, this, g.slot);
        motion->addWidget(b);
        m_gestures << b;
    }

    // The Recordings workspace's plot: wheel zoom, drag pan, Shift+drag box zoom, a hover
    // read-out and cursors; it follows the newest 5 s until the user zooms or pans, and again
    // after a double-click.
    m_plot = new RecordingPlot;
    m_plot->setObjectName(QStringLiteral("livePlot"));
    m_plot->setAxisTitles(tr("time (seconds)"), tr("Encoder position (steps)"));
    m_plot->setToolTip(tr("Wheel: zoom · drag: pan · Shift+drag: zoom to a box · double-click: follow the newest "
                          "%1 s again · right-click: cursors").arg(kPlotWindow));
    m_plot->setMinimumHeight(220);

    m_rate = new QDoubleSpinBox;
    m_rate->setObjectName(QStringLiteral("logRate"));
    m_rate->setRange(1, 1000);
    m_rate->setValue(500);
    m_rate->setDecimals(0);
    m_rate->setSuffix(tr(" Hz"));
    m_rate->setToolTip(tr("Sync-read rate of both servos (applies when polling restarts)"));
    m_record = new QPushButton(tr("Record CSV…"));
    m_record->setObjectName(QStringLiteral("record"));
    connect(m_record, &QPushButton::clicked, this, &ControlWorkspace::toggleRecording);
    m_pausePlot = new QCheckBox(tr("Pause plot"));
    m_status = new QLabel(tr("Not connected. The simulated hand is the default port."));
    m_status->setObjectName(QStringLiteral("status"));
    m_status->setWordWrap(true);
    m_counters = new QLabel;
    auto *logRow = new QHBoxLayout;
    logRow->addWidget(new QLabel(tr("Rate")));
    logRow->addWidget(m_rate);
    logRow->addWidget(m_record);
    logRow->addWidget(m_pausePlot);
    logRow->addStretch();
    logRow->addWidget(m_counters);

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addWidget(m_stopBanner);
    layout->addLayout(panels);
    layout->addLayout(motion);
    m_speedTest = new SpeedTestPanel;
    connect(m_speedTest, &SpeedTestPanel::message, this, &ControlWorkspace::say);
    connect(m_speedTest, &SpeedTestPanel::runRequested, this, [this](int id, int trials) {
        if (m_stopLatched)
            return;
        say(tr("Speed test running on servo %1 (%n trial(s)); Esc stops it.", nullptr, trials).arg(id));
        m_speedTest->setLinkUp(false);
        onBus(BusPriority::Motion, [id, trials](BusSession &s) {
            SpeedTestOptions o;
            o.id = id;
            o.trials = trials;
            (void)s.runSpeedTest(o);
        });
    });
    m_table = new ControlTablePanel;
    // Control-table requests are one-off configuration, queued like the wizard's steps.
    connect(m_table, &ControlTablePanel::readRequested, this, [this](int id, int address) {
        onBus(BusPriority::Wizard, [id, address](BusSession &s) { s.readRegister(id, address); });
    });
    connect(m_table, &ControlTablePanel::writeRequested, this, [this](int id, int address, int value) {
        onBus(BusPriority::Wizard, [id, address, value](BusSession &s) { s.writeRegister(id, address, value); });
    });
    connect(m_table, &ControlTablePanel::changeIdRequested, this, [this](int oldId, int newId) {
        onBus(BusPriority::Wizard, [oldId, newId](BusSession &s) { s.changeId(oldId, newId); });
    });
    connect(m_table, &ControlTablePanel::midpointRequested, this, [this](int id) {
        onBus(BusPriority::Wizard, [id](BusSession &s) { s.calibrateMidpoint(id); });
    });
    // An ID or offset change carried a calibration along: it belongs in the design file too,
    // or the next design sync would bring back limits that no longer describe the servo.
    connect(m_hand->worker(), &BusWorker::calibrationsCarried, this, [this](const QList<MotorCalibration> &c) {
        setCalibrations(c);
        Q_EMIT calibrationsChanged(c);
    });
    auto *tabs = new QTabWidget;
    tabs->addTab(m_plot, tr("Live"));
    tabs->addTab(m_speedTest, tr("Speed test"));
    tabs->addTab(m_table, tr("Control table"));
    m_calibration = new CalibrationPanel;
    connect(m_calibration, &CalibrationPanel::message, this, &ControlWorkspace::say);
    connect(m_calibration, &CalibrationPanel::goalsRequested, this, &ControlWorkspace::sendGoals);
    connect(m_calibration, &CalibrationPanel::designStepsChanged, this, &ControlWorkspace::setStrokeSteps);
    connect(m_calibration, &CalibrationPanel::calibrationsReady, this, [this](const QList<MotorCalibration> &c) {
        setCalibrations(c);
        Q_EMIT calibrationsChanged(c);
    });
    tabs->addTab(m_calibration, tr("Calibration"));
    m_monitor = new BusMonitorPanel(m_hand);
    connect(m_monitor, &BusMonitorPanel::message, this, &ControlWorkspace::say);
    tabs->addTab(m_monitor, tr("Bus monitor"));
    m_health = new HealthPanel;
    tabs->addTab(m_health, tr("Health"));
    m_backup = new BackupPanel(m_hand);
    connect(m_backup, &BackupPanel::message, this, &ControlWorkspace::say);
    tabs->addTab(m_backup, tr("Backup"));
    // The tab a user last worked in opens again, by a name that survives new tabs.
    const QString tabNames[] = {QStringLiteral("live"), QStringLiteral("speedtest"), QStringLiteral("table"),
                                QStringLiteral("calibration"), QStringLiteral("monitor"), QStringLiteral("health"),
                                QStringLiteral("backup")};
    Q_ASSERT(std::size(tabNames) == std::size_t(tabs->count()));
    const QString rememberedTab = QSettings().value(kTabKey).toString();
    for (std::size_t i = 0; i < std::size(tabNames); ++i)
        if (tabNames[i] == rememberedTab)
            tabs->setCurrentIndex(int(i));
    connect(tabs, &QTabWidget::currentChanged, this, [tabNames](int i) {
        if (i >= 0 && std::size_t(i) < std::size(tabNames))
            QSettings().setValue(kTabKey, tabNames[i]);
    });
    layout->addWidget(tabs, 1);
    layout->addLayout(logRow);
    layout->addWidget(m_status);

    refreshPorts();
    onDisconnected({});
    m_status->setText(tr("Not connected. The simulated hand is the default port."));
    selectMotor(0);
}

void ControlWorkspace::refreshPorts()
{
    const QString remembered = QSettings().value(kPortKey, kSim).toString();
    m_port->clear();
    m_port->addItem(tr("Simulated hand"), kSim);
    for (const PortInfo &p : availablePorts()) {
        QString label = p.location;
        if (!p.description.isEmpty())
            label += QStringLiteral(" — ") + p.description;
        m_port->addItem(label, p.location);
        if (!p.advice.isEmpty())
            m_port->setItemData(m_port->count() - 1, p.advice, Qt::ToolTipRole);
    }
    const int index = m_port->findData(remembered);
    if (index >= 0)
        m_port->setCurrentIndex(index);
    else
        m_port->setEditText(remembered);
}

ServoPanel *ControlWorkspace::servoPanel(int motor) const
{
    return m_panels[std::clamp(motor, 0, 1)];
}

QList<QPointF> ControlWorkspace::plotData(int motor) const
{
    const int i = std::clamp(motor, 0, 1);
    QList<QPointF> points;
    points.reserve(qsizetype(m_traceTime[i].size()));
    for (std::size_t k = 0; k < m_traceTime[i].size(); ++k)
        points.append(QPointF(m_traceTime[i][k], m_tracePosition[i][k]));
    return points;
}

BusWorker *ControlWorkspace::busWorker() const
{
    return m_hand->worker();
}

void ControlWorkspace::setCalibrations(const QList<MotorCalibration> &calibrations)
{
    if (calibrations.size() >= 2)
        m_calibrations = calibrations.mid(0, 2);
    for (int i = 0; i < 2; ++i)
        m_panels[i]->setCalibration(m_calibrations[i]);
    m_calibration->setCalibrations(m_calibrations);
    const std::vector<MotorCalibration> c(m_calibrations.begin(), m_calibrations.end());
    onBus(BusPriority::Safety, [c](BusSession &s) { s.setCalibrations(c); });
}

void ControlWorkspace::setDesignStroke(const Stroke &stroke)
{
    m_designStroke = stroke;
    m_calibration->setDesignStroke(stroke);
}

void ControlWorkspace::setDesignDocument(const DesignDocument &doc)
{
    onBus(BusPriority::Logging, [json = compactDesignJson(doc)](BusSession &s) { s.setDesignJson(json); });
}

CalibrationWizard *ControlWorkspace::calibrationWizard() const
{
    return m_wizard;
}

void ControlWorkspace::openCalibrationWizard()
{
    if (!m_wizard) {
        m_wizard = new CalibrationWizard(m_hand, m_calibrations, m_designStroke, m_connected, m_ids, this);
        m_wizard->setAttribute(Qt::WA_DeleteOnClose);
        connect(m_wizard, &CalibrationWizard::message, this, &ControlWorkspace::say);
        connect(m_wizard, &CalibrationWizard::emergencyStopRequested, this, &ControlWorkspace::emergencyStop);
        connect(m_wizard, &CalibrationWizard::designStepsChanged, this, &ControlWorkspace::setStrokeSteps);
        connect(m_wizard, &CalibrationWizard::torqueRequested, this, [this](int motor, bool on) {
            m_panels[std::clamp(motor, 0, 1)]->findChild<QCheckBox *>(QStringLiteral("torque"))->setChecked(on);
        });
        for (ServoPanel *p : m_panels)
            connect(p, &ServoPanel::torqueRequested, m_wizard, &CalibrationWizard::showServoTorque);
        // The Calibration tab's path: the bus's limits now, the design file's `motors` as one edit.
        connect(m_wizard, &CalibrationWizard::calibrationsReady, m_calibration, &CalibrationPanel::calibrationsReady);
    }
    m_wizard->show();
    m_wizard->raise();
    m_wizard->activateWindow();
}

void ControlWorkspace::setOperatingPoint(const std::optional<OperatingPoint> &op, const QString &why)
{
    if (!op) {
        Stroke none;
        none.reason = why;
        setDesignStroke(none);
        for (ServoPanel *p : m_panels)
            p->clearStrokeSteps(why);
        return;
    }
    setDesignStroke(op->stroke);
    for (std::size_t i = 0; i < op->poses.size() && i < 2; ++i)
        setStrokeSteps(int(i), op->poses[i].extension, op->poses[i].flexion);
}

void ControlWorkspace::setStrokeSteps(int motor, int extension, int flexion)
{
    m_panels[std::clamp(motor, 0, 1)]->setStrokeSteps(extension, flexion);
}

void ControlWorkspace::connectToHand(const QString &port)
{
    QSettings().setValue(kPortKey, port);
    const int baud = m_baud->currentData().toInt();
    QSettings().setValue(kBaudKey, baud);
    say(port == kSim ? tr("Connecting to the simulated hand…") : tr("Connecting to %1…").arg(port));
    m_connect->setEnabled(false);
    m_hand->connectTo(port, baud);
}

void ControlWorkspace::disconnectFromHand()
{
    m_hand->disconnectFrom();
}

void ControlWorkspace::toggleConnection()
{
    if (m_connected)
        return disconnectFromHand();
    const int index = m_port->currentIndex();
    const QString text = m_port->currentText();
    const QString port = index >= 0 && m_port->itemText(index) == text ? m_port->itemData(index).toString() : text;
    connectToHand(port.isEmpty() ? text : port);
}

void ControlWorkspace::emergencyStop()
{
    m_hand->emergencyStop(); // pre-empts every waiting request and aborts long operations
    m_stopLatched = true;
    for (ServoPanel *p : m_panels)
        p->findChild<QCheckBox *>(QStringLiteral("torque"))->setChecked(false);
    refreshMotionControls();
    say(tr("Emergency stop: switching torque off…"));
}

void ControlWorkspace::resume()
{
    if (!m_stopLatched)
        return;
    onBus(BusPriority::Safety, [](BusSession &s) { s.clearEmergencyStop(); });
    m_stopLatched = false;
    m_status->setStyleSheet(QString());
    refreshMotionControls();
    say(tr("Emergency stop cleared: switch torque on to move again."));
}

void ControlWorkspace::refreshMotionControls()
{
    const bool allowed = !m_stopLatched;
    m_stopBanner->setVisible(m_stopLatched);
    m_resume->setEnabled(m_stopLatched);
    for (ServoPanel *p : m_panels)
        p->setMotionAllowed(allowed);
    const bool move = allowed && m_connected && m_servosAnswer;
    for (QPushButton *b : m_gestures)
        b->setEnabled(move);
    m_speedTest->setLinkUp(move);
    if (auto *apply = m_calibration->findChild<QPushButton *>(QStringLiteral("applyDesign")))
        apply->setEnabled(move);
}

void ControlWorkspace::onConnected(const QString &description)
{
    m_connected = true;
    m_connect->setEnabled(true);
    m_connect->setText(tr("Disconnect"));
    m_scan->setEnabled(true);
    m_scanAllBauds->setEnabled(true);
    say(tr("Connected: %1. Scanning…").arg(description));
    Q_EMIT connectionChanged(true);
    m_scanRange = tr("IDs 0–20");
    onBus(BusPriority::Scan, [](BusSession &s) { s.scan(0, 20); });
}

void ControlWorkspace::onDisconnected(const QString &reason)
{
    const bool was = m_connected;
    m_connected = false;
    m_recording = false;
    m_connect->setEnabled(true);
    m_connect->setText(tr("Connect"));
    m_scan->setEnabled(false);
    m_scanAllBauds->setEnabled(false);
    m_record->setEnabled(false);
    m_record->setText(tr("Record CSV…"));
    m_servosAnswer = false;
    for (ServoPanel *p : m_panels)
        p->setLinkUp(false);
    m_table->setLinkUp(false);
    m_calibration->setLinkUp(false);
    refreshMotionControls(); // the emergency stop stays latched across a reconnect
    if (!reason.isEmpty())
        say(reason);
    if (was)
        Q_EMIT connectionChanged(false);
}

void ControlWorkspace::onServosFound(const QList<ServoInfo> &servos)
{
    m_ids.clear();
    QStringList names;
    for (const ServoInfo &s : servos) {
        m_ids << s.id;
        names << (s.baud > 0 ? tr("ID %1 (model %2, firmware %3.%4, %5 baud)").arg(s.id).arg(s.model).arg(s.firmwareMajor).arg(s.firmwareMinor).arg(s.baud)
                             : tr("ID %1 (model %2, firmware %3.%4)").arg(s.id).arg(s.model).arg(s.firmwareMajor).arg(s.firmwareMinor));
    }
    bool any = false;
    for (ServoPanel *p : m_panels) {
        const bool present = m_ids.contains(p->id());
        p->setLinkUp(present);
        any = any || present;
    }
    m_servosAnswer = any;
    m_table->setLinkUp(true); // also for servos that are not calibrated motors
    m_calibration->setLinkUp(any);
    refreshMotionControls();
    m_record->setEnabled(!m_ids.isEmpty());
    if (servos.isEmpty()) {
        say(tr("No servo answered on %1. Check power and wiring, or scan with every baud rate.").arg(m_scanRange));
        return;
    }
    QStringList missing;
    for (ServoPanel *p : m_panels)
        if (!m_ids.contains(p->id()))
            missing << QString::number(p->id());
    say(tr("Found %1.").arg(names.join(QStringLiteral(", ")))
        + (missing.isEmpty() ? QString() : tr(" Calibrated ID(s) %1 did not answer.", nullptr, int(missing.size())).arg(missing.join(QStringLiteral(", ")))));
    restartPolling({});
}

void ControlWorkspace::restartPolling(const QString &csvPath)
{
    if (m_ids.isEmpty())
        return;
    LogOptions o;
    o.rate = m_rate->value();
    o.ids.assign(m_ids.begin(), m_ids.end());
    o.block = LogBlock::Full;
    onBus(BusPriority::Logging, [o, csvPath](BusSession &s) { s.startPolling(o, csvPath); });
}

void ControlWorkspace::toggleRecording()
{
    if (m_recording) {
        m_recording = false;
        restartPolling({});
        say(tr("Recording stopped."));
        return;
    }
    const QString path = m_recordPath ? m_recordPath()
                                      : QFileDialog::getSaveFileName(this, tr("Record to CSV"), QString(), tr("CSV files (*.csv)"));
    if (path.isEmpty())
        return;
    m_recording = true;
    restartPolling(path);
    say(tr("Recording to %1 (flushed every 50 ms).").arg(path));
}

void ControlWorkspace::onSamples(const QList<LogRow> &rows)
{
    for (const LogRow &row : rows) {
        // Each logger's clock starts at 0, and the old logger's last rows still arrive after
        // polling was restarted (Record, Stop, speed test, reconnect): the offset moves on when
        // the clock goes back, not when the restart is asked for, so the trace stays in order.
        if (row.time < m_lastRowTime)
            m_timeOffset = m_lastTime;
        m_lastRowTime = row.time;
        const double t = row.time + m_timeOffset;
        m_lastTime = t;
        m_health->addRow(row, t);
        for (const ServoSample &s : row.servos) {
            for (int i = 0; i < 2; ++i) {
                if (m_panels[i]->id() != s.id || !s.ok)
                    continue;
                m_traceTime[i].push_back(t);
                m_tracePosition[i].push_back(s.position);
                m_calibration->setPresentPosition(i, s.position);
                m_latestTheta[i] = s.theta;
                m_haveTheta[i] = true;
            }
        }
        if (!row.event.isEmpty()) {
            m_markerTimes.push_back(t);
            m_markerTexts.append(row.event);
        }
    }
    if (!rows.isEmpty()) {
        for (const ServoSample &s : rows.last().servos)
            for (ServoPanel *p : m_panels)
                if (p->id() == s.id)
                    p->showSample(s);
    }
    // Only the last kKeep seconds are kept.
    const double keepFrom = m_lastTime - kKeep;
    for (int i = 0; i < 2; ++i) {
        const auto first = std::lower_bound(m_traceTime[i].begin(), m_traceTime[i].end(), keepFrom);
        const std::ptrdiff_t n = first - m_traceTime[i].begin();
        m_traceTime[i].erase(m_traceTime[i].begin(), first);
        m_tracePosition[i].erase(m_tracePosition[i].begin(), m_tracePosition[i].begin() + n);
    }
    const auto firstMarker = std::lower_bound(m_markerTimes.begin(), m_markerTimes.end(), keepFrom);
    m_markerTexts.remove(0, firstMarker - m_markerTimes.begin());
    m_markerTimes.erase(m_markerTimes.begin(), firstMarker);
    // The plot points into the vectors just changed: give it them again (the frame is drawn
    // by refreshPlot()).
    showLiveData(false);
}

void ControlWorkspace::showLiveData(bool follow)
{
    const QColor colours[] = {QColor(0x1565c0), QColor(0xef6c00)};
    std::vector<RecordingPlot::Series> series;
    for (int i = 0; i < 2; ++i)
        series.push_back({tr("Motor %1").arg(i + 1), colours[i], m_traceTime[i], m_tracePosition[i], Qt::SolidLine, 2.0});
    std::vector<RecordingPlot::Marker> markers;
    markers.reserve(m_markerTimes.size());
    for (std::size_t k = 0; k < m_markerTimes.size(); ++k)
        markers.push_back({m_markerTimes[k], m_markerTexts[qsizetype(k)]});
    m_plot->setLiveData(std::move(series), std::move(markers), kPlotWindow, follow);
}

void ControlWorkspace::refreshPlot()
{
    for (int i = 0; i < 2; ++i)
        if (m_haveTheta[i])
            Q_EMIT leverAngleMeasured(i, m_latestTheta[i]);
    if (m_pausePlot->isChecked() || !isVisible())
        return;
    showLiveData(true);
    m_plot->update(); // new samples inside a view the user holds still
}

void ControlWorkspace::onCounters(const BusCounters &c)
{
    m_counters->setText(tr("timeouts %1 · checksum errors %2 · refused %3")
                            .arg(c.timeouts)
                            .arg(c.parser.badChecksum + c.parser.badHeader + c.parser.badLength)
                            .arg(c.refused));
}

void ControlWorkspace::say(const QString &text)
{
    m_status->setText(text);
    Q_EMIT statusMessage(text);
}

void ControlWorkspace::sendGoal(int id, int step)
{
    const int speed = m_speed->value();
    const int acc = m_acceleration->value();
    onBus(BusPriority::Motion, [id, step, speed, acc](BusSession &s) { s.setGoal(id, step, speed, acc); });
}

void ControlWorkspace::sendJog(int id, int delta)
{
    if (m_stopLatched)
        return;
    const int speed = m_speed->value();
    const int acc = m_acceleration->value();
    onBus(BusPriority::Motion, [id, delta, speed, acc](BusSession &s) { s.jog(id, delta, speed, acc); });
}

void ControlWorkspace::sendGoals(const QList<int> &ids, const QList<int> &steps)
{
    // A servo with torque off is reported by the bus (it asks the servo, not this window).
    const int speed = m_speed->value();
    const int acc = m_acceleration->value();
    std::vector<GoalCommand> goals;
    for (qsizetype i = 0; i < ids.size() && i < steps.size(); ++i)
        goals.push_back({ids[i], steps[i]});
    onBus(BusPriority::Motion, [goals, speed, acc](BusSession &s) { s.setGoals(goals, speed, acc); });
}

void ControlWorkspace::rock()
{
    sendGoals({m_panels[0]->id(), m_panels[1]->id()}, {m_panels[0]->flexionStep(), m_panels[1]->flexionStep()});
}

void ControlWorkspace::paper()
{
    sendGoals({m_panels[0]->id(), m_panels[1]->id()}, {m_panels[0]->extensionStep(), m_panels[1]->extensionStep()});
}

void ControlWorkspace::scissors()
{
    // Motor 1 drives index and middle (extended: the two blades), motor 2 the others (flexed).
    sendGoals({m_panels[0]->id(), m_panels[1]->id()}, {m_panels[0]->extensionStep(), m_panels[1]->flexionStep()});
}

void ControlWorkspace::selectMotor(int motor)
{
    m_selected = std::clamp(motor, 0, 1);
    for (int i = 0; i < 2; ++i)
        m_panels[i]->setSelected(i == m_selected);
}

void ControlWorkspace::keyPressEvent(QKeyEvent *event)
{
    const int step = m_jogStep->currentData().toInt();
    switch (event->key()) {
    case Qt::Key_Left:
        m_panels[m_selected]->jog(-step);
        return;
    case Qt::Key_Right:
        m_panels[m_selected]->jog(step);
        return;
    case Qt::Key_Up:
        selectMotor(0);
        return;
    case Qt::Key_Down:
        selectMotor(1);
        return;
    default:
        QWidget::keyPressEvent(event);
    }
}

} // namespace dextra
