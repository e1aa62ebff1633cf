// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/play/playsession.h"

#include <QCoreApplication>
#include <QTimer>

#include <algorithm>
#include <cmath>

namespace dextra::play {

PlaySession::PlaySession(QObject *parent)
    : QObject(parent)
    , m_pollTimer(new QTimer(this))
    , m_holdOffTimer(new QTimer(this))
    , m_reconnectTimer(new QTimer(this))
{
    qRegisterMetaType<Prediction>();
    qRegisterMetaType<Throw>();
    qRegisterMetaType<ThrowLatency>();
    m_pollTimer->setTimerType(Qt::PreciseTimer);
    m_pollTimer->setInterval(m_options.pollIntervalMs);
    connect(m_pollTimer, &QTimer::timeout, this, &PlaySession::pollOutput);
    m_holdOffTimer->setSingleShot(true);
    m_holdOffTimer->setTimerType(Qt::PreciseTimer);
    connect(m_holdOffTimer, &QTimer::timeout, this, [this] {
        const bool mayThrow = m_state == OutputState::Connected;
        if (auto t = m_engine.tick(monotonicSeconds(), mayThrow))
            handleThrow(*t);
        else
            armHoldOff();
    });
    m_reconnectTimer->setSingleShot(true);
    connect(m_reconnectTimer, &QTimer::timeout, this, &PlaySession::tryReconnect);
}

PlaySession::~PlaySession()
{
    stop();
}

Status PlaySession::setGameOptions(const GameOptions &options)
{
    Status s = m_engine.setOptions(options);
    if (s)
        Q_EMIT voteChanged();
    return s;
}

void PlaySession::setOptions(const Options &o)
{
    m_options = o;
    m_options.pollIntervalMs = std::clamp(o.pollIntervalMs, 0, 100);
    m_options.reconnectInterval = std::isfinite(o.reconnectInterval) ? std::clamp(o.reconnectInterval, 0.01, 60.0) : 0.5;
    m_pollTimer->setInterval(m_options.pollIntervalMs);
}

void PlaySession::addInput(PredictionInput *input)
{
    if (!input)
        return;
    m_inputs.emplace_back(input);
    connect(input, &PredictionInput::predictionReceived, this, &PlaySession::onPrediction);
    connect(input, &PredictionInput::rejected, this, &PlaySession::inputRejected);
    if (m_running && !input->isRunning())
        if (Status s = input->start(); !s)
            Q_EMIT errorOccurred(s.errorString());
}

void PlaySession::removeInput(PredictionInput *input)
{
    if (!input)
        return;
    disconnect(input, nullptr, this, nullptr);
    m_inputs.erase(std::remove(m_inputs.begin(), m_inputs.end(), QPointer<PredictionInput>(input)), m_inputs.end());
}

std::vector<PredictionInput *> PlaySession::inputs() const
{
    std::vector<PredictionInput *> v;
    for (const auto &p : m_inputs)
        if (p)
            v.push_back(p.data());
    return v;
}

void PlaySession::setOutput(std::unique_ptr<HandOutput> output)
{
    finishInFlight();
    m_pollTimer->stop();
    m_reconnectTimer->stop();
    if (m_output)
        m_output->close();
    m_output = std::move(output);
    setState(OutputState::None, {});
    if (m_running && m_output) {
        if (Status s = m_output->open(); s)
            setState(OutputState::Connected, m_output->description());
        else
            outputFailed(s.errorString());
    }
}

Status PlaySession::start()
{
    m_running = true;
    Status result = Ok{};
    if (m_output && m_state != OutputState::Connected) {
        if (Status s = m_output->open(); s) {
            setState(OutputState::Connected, m_output->description());
        } else {
            outputFailed(s.errorString());
            result = s;
        }
    }
    for (PredictionInput *in : inputs())
        if (!in->isRunning())
            if (Status s = in->start(); !s) {
                Q_EMIT errorOccurred(s.errorString());
                if (result)
                    result = s;
            }
    return result;
}

void PlaySession::stop()
{
    if (!m_running && !m_output)
        return;
    m_running = false;
    for (PredictionInput *in : inputs())
        in->stop();
    m_holdOffTimer->stop();
    m_reconnectTimer->stop();
    // The throw in flight gets its arrival if it comes within the poll; else it is logged as is.
    finishInFlight();
    m_pollTimer->stop();
    if (m_output && m_output->isOpen())
        m_output->close();
    if (m_state != OutputState::None)
        setState(OutputState::None, {});
    m_log.close();
}

Status PlaySession::openLatencyLog(const QString &path, const QStringList &comments)
{
    return m_log.open(path, comments);
}

void PlaySession::resetGame()
{
    m_engine.reset();
    m_latencies.clear();
    m_commandStats.clear();
    m_arrivalStats.clear();
    m_totalStats.clear();
    Q_EMIT voteChanged();
}

void PlaySession::feed(const Prediction &p)
{
    onPrediction(p);
}

void PlaySession::onPrediction(const Prediction &p)
{
    const bool mayThrow = m_state == OutputState::Connected;
    const std::optional<Throw> t = m_engine.feed(p, mayThrow);
    // A throw's command goes out before anyone hears of the prediction: the GUI's reaction to
    // it (the vote, the animation) is not on the prediction → command path.
    if (t)
        handleThrow(*t);
    Q_EMIT predictionAccepted(p);
    Q_EMIT voteChanged();
    if (!t)
        armHoldOff();
}

void PlaySession::armHoldOff()
{
    if (const auto ends = m_engine.holdOffEnds()) {
        const double wait = *ends - monotonicSeconds();
        m_holdOffTimer->start(int(std::max(0.0, std::ceil(wait * 1000.0))));
    }
}

void PlaySession::handleThrow(const Throw &t)
{
    m_holdOffTimer->stop();
    ThrowLatency l;
    l.throwIndex = t.index;
    l.human = t.human;
    l.hand = t.hand;
    l.outcome = t.outcome;
    l.confidence = t.trigger.confidence;
    l.senderTime = t.trigger.senderTime;
    l.received = t.trigger.receivedAt;
    // The command first; the throw and the one it supersedes are announced after it.
    const Status s = m_output ? m_output->show(t.hand) : Status(Error{tr("no output")});
    const double sent = monotonicSeconds();
    Q_EMIT throwMade(t);
    if (m_inFlight) {
        m_inFlight->superseded = true;
        record(*m_inFlight);
        m_inFlight.reset();
    }
    if (!m_output) {
        l.error = s.errorString();
        record(l);
        return;
    }
    l.output = m_output->kind();
    if (!s) {
        ++m_outputErrors;
        l.error = s.errorString();
        record(l);
        Q_EMIT errorOccurred(s.errorString());
        if (!m_output->isOpen())
            outputFailed(s.errorString());
        return;
    }
    l.sent = true;
    l.toCommand = sent - l.received;
    if (m_output->tracksArrival()) {
        m_inFlight = l;
        if (!m_pollTimer->isActive())
            m_pollTimer->start();
    } else {
        record(l);
    }
}

void PlaySession::pollOutput()
{
    if (!m_inFlight || !m_output) {
        m_pollTimer->stop();
        return;
    }
    auto r = m_output->poll();
    if (!r) {
        ThrowLatency l = *m_inFlight;
        m_inFlight.reset();
        m_pollTimer->stop();
        l.error = r.errorString();
        record(l);
        ++m_outputErrors;
        outputFailed(r.errorString());
        return;
    }
    if (!r->has_value())
        return;
    const Arrival &a = **r;
    ThrowLatency l = *m_inFlight;
    m_inFlight.reset();
    m_pollTimer->stop();
    l.timedOut = a.timedOut;
    l.stalled = a.stalled;
    l.noMotion = a.noMotion;
    if (const std::optional<double> delay = m_output->commandDelay())
        l.toCommand += *delay;
    if (!a.timedOut && !a.noMotion)
        l.toArrival = std::max(0.0, a.time - m_output->lastCommandTime());
    record(l);
}

void PlaySession::finishInFlight()
{
    if (!m_inFlight)
        return;
    ThrowLatency l = *m_inFlight;
    m_inFlight.reset();
    l.error = tr("stopped before arrival");
    record(l);
}

void PlaySession::record(ThrowLatency l)
{
    if (l.sent)
        m_commandStats.add(l.toCommand);
    if (l.toArrival) {
        m_arrivalStats.add(*l.toArrival);
        m_totalStats.add(*l.total());
    }
    if (m_log.isOpen())
        if (Status s = m_log.write(latencyRecord(l)); !s) {
            Q_EMIT errorOccurred(s.errorString());
            m_log.close();
        }
    m_latencies.push_back(l);
    if (m_latencies.size() > 100000)
        m_latencies.erase(m_latencies.begin(), m_latencies.begin() + 10000);
    Q_EMIT latencyMeasured(l);
}

void PlaySession::outputFailed(const QString &why)
{
    finishInFlight();
    m_pollTimer->stop();
    if (m_output)
        m_output->close();
    setState(OutputState::Reconnecting, why);
    if (m_running)
        m_reconnectTimer->start(int(m_options.reconnectInterval * 1000.0));
}

void PlaySession::tryReconnect()
{
    if (!m_running || !m_output)
        return;
    if (Status s = m_output->open(); s) {
        ++m_reconnects;
        setState(OutputState::Connected, m_output->description());
        // A new start for the game too: the old answer may not be what the hand shows.
        m_engine.clearWindow();
        Q_EMIT voteChanged();
    } else {
        setState(OutputState::Reconnecting, s.errorString());
        m_reconnectTimer->start(int(m_options.reconnectInterval * 1000.0));
    }
}

void PlaySession::setState(OutputState s, const QString &message)
{
    if (s == m_state && message == m_stateMessage)
        return;
    m_state = s;
    m_stateMessage = message;
    Q_EMIT outputStateChanged(s, message);
}

} // namespace dextra::play
