// SPDX-License-Identifier: GPL-3.0-or-later
#include "play/playworkspace.h"

#include "play/latencyhistogram.h"
#include "play/playsettings.h"
#include "play/symboldisplay.h"

#include "dextra/bus/handconnection.h"
#include "dextra/bus/transport.h"
#include "dextra/play/keyinput.h"
#include "dextra/play/replayinput.h"
#include "dextra/play/udpinput.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>

#include <cmath>

namespace dextra {

using namespace dextra::play;

namespace {

QString symbolLetter(Symbol s)
{
    switch (s) {
    case Symbol::Rock:
        return PlayWorkspace::tr("R", "rock, one letter");
    case Symbol::Paper:
        return PlayWorkspace::tr("P", "paper, one letter");
    case Symbol::Scissors:
        return PlayWorkspace::tr("S", "scissors, one letter");
    }
    return {};
}

QString symbolWord(Symbol s)
{
    switch (s) {
    case Symbol::Rock:
        return PlayWorkspace::tr("rock");
    case Symbol::Paper:
        return PlayWorkspace::tr("paper");
    case Symbol::Scissors:
        return PlayWorkspace::tr("scissors");
    }
    return {};
}

QString outcomeText(Outcome o)
{
    switch (o) {
    case Outcome::HandWins:
        return PlayWorkspace::tr("hand wins");
    case Outcome::Tie:
        return PlayWorkspace::tr("tie");
    case Outcome::HumanWins:
        return PlayWorkspace::tr("you win");
    }
    return {};
}

QString msText(double seconds)
{
    return PlayWorkspace::tr("%1 ms").arg(seconds * 1e3, 0, 'f', 1);
}

} // namespace

PlayWorkspace::PlayWorkspace(QWidget *parent)
    : QWidget(parent)
    , m_session(std::make_unique<PlaySession>())
    , m_keys(new KeyPredictionInput(this))
    , m_human(new SymbolDisplay(tr("You (detected)"), this))
    , m_vote(new SymbolDisplay(tr("Vote"), this))
    , m_hand(new SymbolDisplay(tr("Hand"), this))
    , m_windowStrip(new QLabel(this))
    , m_score(new QLabel(this))
    , m_state(new QLabel(this))
    , m_counters(new QLabel(this))
    , m_latencyText(new QLabel(this))
    , m_history(new QListWidget(this))
    , m_histogram(new LatencyHistogram(this))
    , m_refreshTimer(new QTimer(this))
    , m_idleTimer(new QTimer(this))
    , m_animationTimer(new QTimer(this))
{
    if (auto op = operatingPoint(DesignDocument{}))
        m_operatingPoint = *op;
    setFocusPolicy(Qt::StrongFocus);
    PlaySession::Options so;
    so.pollIntervalMs = 2;
    m_session->setOptions(so);
    m_session->addInput(m_keys);

    m_hand->setAccent(QColor(0x2a, 0x7a, 0xd5));
    m_human->setAccent(QColor(0xd5, 0x7a, 0x2a));
    m_vote->setAccent(QColor(0x80, 0x80, 0x80));
    m_windowStrip->setAlignment(Qt::AlignCenter);
    m_windowStrip->setObjectName(QStringLiteral("voteWindow"));
    m_score->setAlignment(Qt::AlignCenter);
    m_score->setObjectName(QStringLiteral("score"));
    QFont big = m_score->font();
    big.setPointSizeF(big.pointSizeF() * 1.6);
    big.setBold(true);
    m_score->setFont(big);
    m_windowStrip->setFont(big);
    m_state->setObjectName(QStringLiteral("outputState"));
    m_state->setWordWrap(true);
    m_counters->setObjectName(QStringLiteral("inputCounters"));
    m_counters->setWordWrap(true);
    m_latencyText->setObjectName(QStringLiteral("latencySummary"));
    m_latencyText->setWordWrap(true);
    m_history->setMaximumWidth(260);
    m_history->setFocusPolicy(Qt::NoFocus);
    m_histogram->setBinning(20, 10); // 0…200 ms: the human perception budget (paper Fig. 2)

    auto *displays = new QHBoxLayout;
    displays->addWidget(m_human, 1);
    displays->addWidget(m_vote, 1);
    displays->addWidget(m_hand, 1);

    m_details = new QWidget(this);
    auto *details = new QHBoxLayout(m_details);
    details->setContentsMargins(0, 0, 0, 0);
    auto *histogramColumn = new QVBoxLayout;
    histogramColumn->addWidget(m_histogram, 1);
    histogramColumn->addWidget(m_latencyText);
    details->addLayout(histogramColumn, 3);
    auto *historyColumn = new QVBoxLayout;
    historyColumn->addWidget(new QLabel(tr("History"), m_details));
    historyColumn->addWidget(m_history, 1);
    historyColumn->addWidget(m_counters);
    details->addLayout(historyColumn, 1);

    m_controls = buildControls();
    auto *main = new QVBoxLayout(this);
    main->addWidget(m_controls);
    main->addLayout(displays, 3);
    main->addWidget(m_windowStrip);
    main->addWidget(m_score);
    main->addWidget(m_state);
    main->addWidget(m_details, 2);

    m_refreshTimer->setSingleShot(true);
    m_refreshTimer->setInterval(30);
    connect(m_refreshTimer, &QTimer::timeout, this, &PlayWorkspace::refresh);
    m_idleTimer->setSingleShot(true);
    connect(m_idleTimer, &QTimer::timeout, this, [this] {
        m_animationStep = 0;
        m_animationTimer->start(600);
        idleTick();
    });
    connect(m_animationTimer, &QTimer::timeout, this, &PlayWorkspace::idleTick);

    connect(m_session.get(), &PlaySession::predictionAccepted, this, &PlayWorkspace::onPrediction);
    connect(m_session.get(), &PlaySession::voteChanged, this, &PlayWorkspace::scheduleRefresh);
    connect(m_session.get(), &PlaySession::throwMade, this, &PlayWorkspace::onThrow);
    connect(m_session.get(), &PlaySession::latencyMeasured, this, &PlayWorkspace::onLatency);
    connect(m_session.get(), &PlaySession::outputStateChanged, this, &PlayWorkspace::onState);
    connect(m_session.get(), &PlaySession::inputRejected, this, [this](const QString &why) {
        m_lastRejected = why;
        scheduleRefresh();
    });
    connect(m_session.get(), &PlaySession::errorOccurred, this, &PlayWorkspace::statusMessage);

    loadSettings();
    applyGameOptions();
    (void)m_session->start(); // the keyboard; no output until connected
    onState(OutputState::None, {});
    refresh();
}

PlayWorkspace::~PlayWorkspace()
{
    // The session puts the hand in its safe state before the inputs go away.
    m_session->stop();
    m_session.reset();
}

QWidget *PlayWorkspace::buildControls()
{
    auto *box = new QWidget(this);
    auto *row = new QHBoxLayout(box);
    row->setContentsMargins(0, 0, 0, 0);

    auto *game = new QGroupBox(tr("Game"), box);
    auto *gameForm = new QFormLayout(game);
    m_policy = new QComboBox(game);
    m_policy->addItem(tr("Tie or beat (paper)"), int(Policy::TieOrBeat));
    m_policy->addItem(tr("Always beat"), int(Policy::Beat));
    m_policy->addItem(tr("Always tie"), int(Policy::Tie));
    m_policy->addItem(tr("Random (fair)"), int(Policy::Random));
    m_policy->setObjectName(QStringLiteral("policy"));
    gameForm->addRow(tr("Policy"), m_policy);
    m_beatProbability = new QDoubleSpinBox(game);
    m_beatProbability->setRange(0, 1);
    m_beatProbability->setSingleStep(0.05);
    m_beatProbability->setValue(0.5);
    m_beatProbability->setToolTip(tr("Tie or beat: probability that the hand beats rather than ties"));
    gameForm->addRow(tr("P(beat)"), m_beatProbability);
    m_window = new QSpinBox(game);
    m_window->setRange(VoteWindow::kMinLength, VoteWindow::kMaxLength);
    m_window->setValue(VoteWindow::kDefaultLength);
    m_window->setObjectName(QStringLiteral("window"));
    gameForm->addRow(tr("Vote window"), m_window);
    m_rule = new QComboBox(game);
    m_rule->addItem(tr("Plurality (ties: newest)"), int(MajorityRule::Plurality));
    m_rule->addItem(tr("Absolute (more than half)"), int(MajorityRule::Absolute));
    gameForm->addRow(tr("Majority"), m_rule);
    m_holdOff = new QSpinBox(game);
    m_holdOff->setRange(0, 10000);
    m_holdOff->setSingleStep(50);
    m_holdOff->setSuffix(tr(" ms"));
    m_holdOff->setValue(250);
    m_holdOff->setObjectName(QStringLiteral("holdOff"));
    gameForm->addRow(tr("Hold-off"), m_holdOff);
    m_minConfidence = new QDoubleSpinBox(game);
    m_minConfidence->setRange(0, 1);
    m_minConfidence->setSingleStep(0.05);
    gameForm->addRow(tr("Min. confidence"), m_minConfidence);
    auto *newGame = new QPushButton(tr("New game"), game);
    gameForm->addRow(newGame);
    connect(newGame, &QPushButton::clicked, this, [this] {
        m_session->resetGame();
        m_history->clear();
        m_hand->setSymbol(std::nullopt);
        m_hand->setDetail({});
        m_histogram->setSamples({});
        refresh();
    });
    for (QComboBox *c : {m_policy, m_rule})
        connect(c, &QComboBox::currentIndexChanged, this, &PlayWorkspace::applyGameOptions);
    for (QSpinBox *s : {m_window, m_holdOff})
        connect(s, &QSpinBox::valueChanged, this, &PlayWorkspace::applyGameOptions);
    for (QDoubleSpinBox *s : {m_beatProbability, m_minConfidence})
        connect(s, &QDoubleSpinBox::valueChanged, this, &PlayWorkspace::applyGameOptions);
    row->addWidget(game);

    auto *inputs = new QGroupBox(tr("Predictions"), box);
    auto *inForm = new QFormLayout(inputs);
    inForm->addRow(new QLabel(tr("Keys R / P / S play by hand."), inputs));
    m_udpPort = new QSpinBox(inputs);
    m_udpPort->setRange(0, 65535);
    m_udpPort->setValue(5005);
    m_udpListen = new QPushButton(tr("Listen"), inputs);
    m_udpListen->setCheckable(true);
    auto *udpRow = new QHBoxLayout;
    udpRow->addWidget(m_udpPort);
    udpRow->addWidget(m_udpListen);
    inForm->addRow(tr("UDP port"), udpRow);
    connect(m_udpListen, &QPushButton::toggled, this, [this](bool on) {
        if (!on) {
            stopUdp();
            return;
        }
        saveSettings();
        if (Status s = listenUdp(quint16(m_udpPort->value())); !s) {
            Q_EMIT statusMessage(s.errorString());
            const QSignalBlocker block(m_udpListen);
            m_udpListen->setChecked(false);
        }
    });
    auto *replay = new QPushButton(tr("Replay log…"), inputs);
    inForm->addRow(replay);
    connect(replay, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Replay a prediction log"), {},
                                                          tr("Prediction logs (*.log *.txt);;All files (*)"));
        if (path.isEmpty())
            return;
        if (Status s = startReplay(path); !s)
            Q_EMIT statusMessage(s.errorString());
    });
    row->addWidget(inputs);

    auto *hand = new QGroupBox(tr("Hand"), box);
    auto *handForm = new QFormLayout(hand);
    m_outputKind = new QComboBox(hand);
    m_outputKind->addItem(tr("Simulated hand"), QStringLiteral("sim"));
    m_outputKind->addItem(tr("Servo bus"), QStringLiteral("bus"));
    m_outputKind->addItem(tr("Gesture firmware (ESP32)"), QStringLiteral("gesture"));
    handForm->addRow(tr("Output"), m_outputKind);
    m_port = new QLineEdit(hand);
    m_port->setPlaceholderText(tr("/dev/ttyACM0"));
    m_port->setEnabled(false);
    handForm->addRow(tr("Port"), m_port);
    connect(m_outputKind, &QComboBox::currentIndexChanged, this, [this] {
        m_port->setEnabled(m_outputKind->currentData().toString() != QLatin1String("sim"));
        saveSettings();
    });
    connect(m_port, &QLineEdit::editingFinished, this, &PlayWorkspace::saveSettings);
    m_connect = new QPushButton(tr("Connect"), hand);
    m_connect->setObjectName(QStringLiteral("connect"));
    connect(m_connect, &QPushButton::clicked, this, [this] {
        if (m_session->output())
            disconnectOutput();
        else
            connectOutput();
    });
    handForm->addRow(m_connect);
    auto *csv = new QPushButton(tr("Log latency to CSV…"), hand);
    csv->setCheckable(true);
    csv->setToolTip(tr("One line per throw, written as it happens"));
    connect(csv, &QPushButton::toggled, this, [this, csv](bool on) {
        if (!on) {
            m_session->closeLatencyLog();
            return;
        }
        const QString path = QFileDialog::getSaveFileName(this, tr("Latency log"), QStringLiteral("latency.csv"),
                                                          tr("CSV files (*.csv)"));
        Status s = path.isEmpty() ? Status(Error{tr("no file chosen")}) : m_session->openLatencyLog(path);
        if (!s) {
            if (!path.isEmpty())
                Q_EMIT statusMessage(s.errorString());
            const QSignalBlocker block(csv);
            csv->setChecked(false);
        }
    });
    handForm->addRow(csv);
    auto *exhibition = new QPushButton(tr("Exhibition mode"), hand);
    connect(exhibition, &QPushButton::clicked, this, [this] { setExhibitionMode(true); });
    handForm->addRow(exhibition);
    m_idleSeconds = new QSpinBox(hand);
    m_idleSeconds->setRange(1, 3600);
    m_idleSeconds->setValue(int(m_idleTimeout));
    m_idleSeconds->setSuffix(tr(" s"));
    connect(m_idleSeconds, &QSpinBox::valueChanged, this, [this](int v) {
        setIdleTimeout(v);
        saveSettings();
    });
    handForm->addRow(tr("Idle after"), m_idleSeconds);
    row->addWidget(hand);
    row->addStretch(1);
    return box;
}

void PlayWorkspace::applyGameOptions()
{
    GameOptions o = m_session->gameOptions();
    o.policy = Policy(m_policy->currentData().toInt());
    o.rule = MajorityRule(m_rule->currentData().toInt());
    o.window = m_window->value();
    o.holdOff = m_holdOff->value() / 1000.0;
    o.beatProbability = m_beatProbability->value();
    o.minConfidence = m_minConfidence->value();
    m_beatProbability->setEnabled(o.policy == Policy::TieOrBeat);
    if (Status s = m_session->setGameOptions(o); !s)
        Q_EMIT statusMessage(s.errorString());
    m_keys->setBurst(o.window);
    saveSettings();
    scheduleRefresh();
}

void PlayWorkspace::loadSettings()
{
    // Signals blocked: the options are applied once, by the caller.
    const auto pick = [](QComboBox *c, const QVariant &wanted) {
        const int i = c->findData(wanted);
        if (i >= 0)
            c->setCurrentIndex(i);
    };
    const QSignalBlocker b1(m_policy), b2(m_rule), b3(m_window), b4(m_holdOff), b5(m_beatProbability),
        b6(m_minConfidence), b7(m_udpPort), b8(m_outputKind), b9(m_idleSeconds);
    if (auto p = policyFromName(settings::value(settings::kPlayPolicy).toString()))
        pick(m_policy, int(*p));
    if (auto r = majorityRuleFromName(settings::value(settings::kPlayRule).toString()))
        pick(m_rule, int(*r));
    m_window->setValue(settings::value(settings::kPlayWindow).toInt());
    m_holdOff->setValue(settings::value(settings::kPlayHoldOffMs).toInt());
    m_beatProbability->setValue(settings::value(settings::kPlayBeatProbability).toDouble());
    m_minConfidence->setValue(settings::value(settings::kPlayMinConfidence).toDouble());
    m_udpPort->setValue(settings::value(settings::kPlayUdpPort).toInt());
    pick(m_outputKind, settings::value(settings::kPlayOutput).toString());
    m_port->setText(settings::value(settings::kPlayPort).toString());
    m_port->setEnabled(m_outputKind->currentData().toString() != QLatin1String("sim"));
    m_idleSeconds->setValue(settings::value(settings::kPlayIdleSeconds).toInt());
    m_idleTimeout = m_idleSeconds->value();
}

void PlayWorkspace::saveSettings() const
{
    settings::setValue(settings::kPlayPolicy, policyName(Policy(m_policy->currentData().toInt())));
    settings::setValue(settings::kPlayRule, majorityRuleName(MajorityRule(m_rule->currentData().toInt())));
    settings::setValue(settings::kPlayWindow, m_window->value());
    settings::setValue(settings::kPlayHoldOffMs, m_holdOff->value());
    settings::setValue(settings::kPlayBeatProbability, m_beatProbability->value());
    settings::setValue(settings::kPlayMinConfidence, m_minConfidence->value());
    settings::setValue(settings::kPlayUdpPort, m_udpPort->value());
    settings::setValue(settings::kPlayOutput, m_outputKind->currentData().toString());
    settings::setValue(settings::kPlayPort, m_port->text());
    settings::setValue(settings::kPlayIdleSeconds, m_idleSeconds->value());
}

void PlayWorkspace::setOperatingPoint(const std::optional<OperatingPoint> &op, const QString &whyNone)
{
    m_operatingPoint = op;
    m_noOperatingPoint = whyNone;
}

bool PlayWorkspace::setOutputSelection(const QString &kind, const QString &port)
{
    const int i = m_outputKind->findData(kind);
    if (i < 0)
        return false;
    m_outputKind->setCurrentIndex(i);
    if (!port.isEmpty() || kind == QLatin1String("sim"))
        m_port->setText(port);
    saveSettings();
    return true;
}

void PlayWorkspace::setHandConnection(HandConnection *connection)
{
    if (m_handConnection)
        disconnect(m_handConnection, nullptr, this, nullptr);
    m_handConnection = connection;
    if (!connection)
        return;
    connect(connection, &HandConnection::stateChanged, this, [this](bool up, const QString &text) {
        if (!m_connectWhenLinked)
            return;
        m_connectWhenLinked = false;
        if (up)
            connectOutput();
        else
            Q_EMIT statusMessage(text);
    });
}

void PlayWorkspace::connectOutput()
{
    const QString kind = m_outputKind->currentData().toString();
    const QString port = m_port->text().trimmed();
    const bool shared = m_handConnection && kind != QLatin1String("gesture");
    const bool linked = shared && m_handConnection->isConnected();
    if (kind != QLatin1String("sim") && port.isEmpty() && !linked) {
        Q_EMIT statusMessage(tr("Enter the serial port of the hand first."));
        return;
    }
    std::unique_ptr<HandOutput> out;
    if (kind == QLatin1String("gesture")) {
        out = std::make_unique<GestureOutput>(port);
    } else {
        if (!m_operatingPoint) {
            onState(OutputState::None, m_noOperatingPoint);
            Q_EMIT statusMessage(m_noOperatingPoint);
            return;
        }
        if (!m_handConnection) {
            Q_EMIT statusMessage(tr("Play has no link to the hand: it shares the window's one connection."));
            return;
        }
        if (!linked) {
            // The one link comes up first (for every workspace); Play follows it.
            m_connectWhenLinked = true;
            if (!m_handConnection->isConnecting())
                m_handConnection->connectTo(kind == QLatin1String("sim") ? QStringLiteral("sim") : port);
            Q_EMIT statusMessage(tr("Connecting to the hand…"));
            return;
        }
        BusOutputOptions options;
        options.pollInterval = 0.002; // the session's timer; the logger's rows serve when it runs
        out = std::make_unique<ConnectionHandOutput>(*m_handConnection, *m_operatingPoint, options, m_exhibition);
    }
    connectOutput(std::move(out));
}

void PlayWorkspace::connectOutput(std::unique_ptr<HandOutput> output)
{
    m_session->setOutput(std::move(output));
    if (m_session->output() && m_session->outputState() == OutputState::None) {
        if (Status s = m_session->start(); !s)
            Q_EMIT statusMessage(s.errorString());
    }
    onState(m_session->outputState(), m_session->outputMessage());
}

void PlayWorkspace::disconnectOutput()
{
    m_connectWhenLinked = false;
    m_session->setOutput(nullptr);
    onState(OutputState::None, {});
}

Status PlayWorkspace::listenUdp(quint16 port)
{
    stopUdp();
    m_udp = new UdpPredictionInput(port, QHostAddress::Any, this);
    if (Status s = m_udp->start(); !s) {
        delete m_udp;
        m_udp = nullptr;
        return s;
    }
    m_session->addInput(m_udp);
    connect(m_udp, &PredictionInput::countersChanged, this, &PlayWorkspace::scheduleRefresh);
    scheduleRefresh();
    return Ok{};
}

void PlayWorkspace::stopUdp()
{
    if (!m_udp)
        return;
    m_session->removeInput(m_udp);
    m_udp->stop();
    m_udp->deleteLater();
    m_udp = nullptr;
    scheduleRefresh();
}

quint16 PlayWorkspace::udpPort() const
{
    return m_udp ? m_udp->boundPort() : 0;
}

Status PlayWorkspace::startReplay(const QString &path, double speed)
{
    auto log = loadReplayLog(path);
    if (!log)
        return log.error();
    if (m_replay) {
        m_session->removeInput(m_replay);
        m_replay->deleteLater();
    }
    m_replay = new ReplayPredictionInput(std::move(log).value(), path, this);
    m_replay->setSpeed(speed);
    m_session->addInput(m_replay);
    connect(m_replay, &PredictionInput::countersChanged, this, &PlayWorkspace::scheduleRefresh);
    if (Status s = m_replay->start(); !s)
        return s;
    scheduleRefresh();
    return Ok{};
}

void PlayWorkspace::setExhibitionMode(bool on)
{
    if (on == m_exhibition)
        return;
    m_exhibition = on;
    if (QWidget *w = window(); w && w->isVisible()) {
        if (on)
            w->showFullScreen();
        else
            w->showNormal();
    }
    applyExhibitionLook();
    // The kiosk brings the shared link back by itself after a disconnect.
    if (auto *shared = dynamic_cast<ConnectionHandOutput *>(m_session->output()))
        shared->setReconnect(on);
    if (on) {
        setFocus();
        m_idleTimer->start(int(m_idleTimeout * 1000));
        // The hand comes back by itself after a disconnect (PlaySession reconnects).
        if (!m_session->output())
            connectOutput();
    } else {
        m_idleTimer->stop();
        m_animationTimer->stop();
        refresh();
    }
    Q_EMIT exhibitionModeChanged(on);
}

void PlayWorkspace::applyExhibitionLook()
{
    m_controls->setVisible(!m_exhibition);
    m_details->setVisible(!m_exhibition);
    m_state->setVisible(!m_exhibition || m_session->outputState() != OutputState::Connected);
    QFont f = font();
    f.setPointSizeF(font().pointSizeF() * (m_exhibition ? 2.4 : 1.6));
    f.setBold(true);
    m_score->setFont(f);
    m_windowStrip->setFont(f);
}

void PlayWorkspace::setIdleTimeout(double seconds)
{
    if (!std::isfinite(seconds) || seconds <= 0)
        return;
    m_idleTimeout = seconds;
    if (m_exhibition && !m_animationTimer->isActive())
        m_idleTimer->start(int(m_idleTimeout * 1000));
}

bool PlayWorkspace::idleAnimating() const
{
    return m_animationTimer->isActive();
}

void PlayWorkspace::idleTick()
{
    // Cycle the displays through the three symbols and invite the next visitor.
    const Symbol s = kSymbols[std::size_t(m_animationStep % 3)];
    m_hand->setSymbol(s);
    m_hand->setDetail(tr("Show me your hand!"));
    m_human->setSymbol(kSymbols[std::size_t((m_animationStep + 1) % 3)]);
    m_human->setDetail({});
    ++m_animationStep;
}

void PlayWorkspace::keyPressEvent(QKeyEvent *event)
{
    if (event->key() == Qt::Key_Escape && m_exhibition) {
        setExhibitionMode(false);
        return;
    }
    if (event->key() == Qt::Key_F11) {
        setExhibitionMode(!m_exhibition);
        return;
    }
    const QString text = event->text();
    if (text.size() == 1 && symbolFromKey(text.at(0))) {
        m_keys->press(text.at(0));
        return;
    }
    QWidget::keyPressEvent(event);
}

void PlayWorkspace::onPrediction(const Prediction &p)
{
    if (m_animationTimer->isActive()) {
        m_animationTimer->stop();
        m_hand->setSymbol(m_session->engine().lastThrow() ? std::optional(m_session->engine().lastThrow()->hand) : std::nullopt);
        m_hand->setDetail({});
    }
    if (m_exhibition)
        m_idleTimer->start(int(m_idleTimeout * 1000));
    m_human->setSymbol(p.symbol);
    m_human->setDetail(tr("confidence %1").arg(p.confidence, 0, 'f', 2));
    scheduleRefresh();
}

void PlayWorkspace::onThrow(const Throw &t)
{
    m_hand->setSymbol(t.hand);
    m_hand->setDetail(outcomeText(t.outcome));
    m_history->insertItem(0, tr("#%1  %2 → %3  (%4)").arg(t.index).arg(symbolWord(t.human), symbolWord(t.hand), outcomeText(t.outcome)));
    while (m_history->count() > 200)
        delete m_history->takeItem(m_history->count() - 1);
    scheduleRefresh();
}

void PlayWorkspace::onLatency(const ThrowLatency &)
{
    const PlaySession &s = *m_session;
    const bool arrival = s.totalLatency().count() > 0;
    m_histogram->setSamples(arrival ? s.totalLatency().samples() : s.commandLatency().samples());
    QString text = tr("Prediction → command: mean %1, max %2 (%n throw(s))", nullptr, int(s.commandLatency().count()))
                       .arg(msText(s.commandLatency().mean()), msText(s.commandLatency().max()));
    if (arrival)
        text += QLatin1Char('\n')
            + tr("Command → at target: mean %1, p95 %2.  Total: mean %3, p95 %4")
                  .arg(msText(s.arrivalLatency().mean()), msText(s.arrivalLatency().percentile(95)),
                       msText(s.totalLatency().mean()), msText(s.totalLatency().percentile(95)));
    m_latencyText->setText(text);
}

void PlayWorkspace::onState(OutputState s, const QString &message)
{
    switch (s) {
    case OutputState::None:
        m_state->setText(message.isEmpty() ? tr("Hand: not connected (keys still vote).") : tr("Hand: not connected — %1").arg(message));
        m_connect->setText(tr("Connect"));
        break;
    case OutputState::Connected:
        m_state->setText(tr("Hand: connected — %1").arg(message));
        m_connect->setText(tr("Disconnect"));
        break;
    case OutputState::Reconnecting:
        m_state->setText(tr("Hand: connection lost, reconnecting (torque off until it is back) — %1").arg(message));
        m_connect->setText(tr("Disconnect"));
        break;
    }
    if (m_exhibition)
        applyExhibitionLook();
}

void PlayWorkspace::scheduleRefresh()
{
    if (!m_refreshTimer->isActive())
        m_refreshTimer->start();
}

void PlayWorkspace::refresh()
{
    const GameEngine &g = m_session->engine();
    const VoteResult v = g.currentVote();
    m_vote->setSymbol(v.symbol);
    m_vote->setDetail(v.size > 0 ? tr("%1 of %2 votes").arg(v.symbol ? v.votesFor(*v.symbol) : 0).arg(v.size) : QString());
    QStringList cells;
    for (Symbol s : g.window().entries())
        cells << symbolLetter(s);
    while (cells.size() < g.window().length())
        cells << tr("·");
    m_windowStrip->setText(cells.join(QLatin1Char(' ')));
    // The hand still shows its last throw, but once the window was cleared (a new player,
    // a reconnect) that outcome belongs to the previous round, not to the symbol now seen.
    if (const auto &last = g.lastThrow(); last && !m_animationTimer->isActive()) {
        const int missing = g.options().requireFullWindow ? g.window().length() - g.window().size() : 0;
        m_hand->setDetail(g.lastThrowStands() ? outcomeText(last->outcome)
                          : missing > 0      ? tr("new round: %n more prediction(s) to vote", nullptr, missing)
                                             : tr("new round"));
    }
    m_score->setText(scoreText());
    m_counters->setText(countersText());
}

QString PlayWorkspace::scoreText() const
{
    const Score &s = m_session->engine().score();
    return tr("Hand %1 · Ties %2 · You %3").arg(s.handWins).arg(s.ties).arg(s.humanWins);
}

QString PlayWorkspace::stateText() const
{
    return m_state->text();
}

QString PlayWorkspace::countersText() const
{
    InputCounters sum;
    for (PredictionInput *in : m_session->inputs()) {
        const InputCounters &c = in->counters();
        sum.received += c.received;
        sum.valid += c.valid;
        sum.malformed += c.malformed;
        sum.unknownSymbol += c.unknownSymbol;
        sum.noSymbol += c.noSymbol;
    }
    const GameCounters &g = m_session->engine().counters();
    QString text = tr("Messages %1: valid %2, malformed %3, unknown symbol %4, no hand %5; low confidence %6")
                       .arg(sum.received).arg(sum.valid).arg(sum.malformed).arg(sum.unknownSymbol).arg(sum.noSymbol)
                       .arg(g.lowConfidence);
    if (!m_lastRejected.isEmpty())
        text += QLatin1Char('\n') + tr("Last rejected: %1").arg(m_lastRejected.left(120));
    if (m_udp)
        text += QLatin1Char('\n') + tr("Listening on UDP port %1").arg(m_udp->boundPort());
    return text;
}

} // namespace dextra
