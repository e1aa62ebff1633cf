// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/play/game.h"
#include "dextra/play/handoutput.h"
#include "dextra/play/latency.h"
#include "dextra/play/predictioninput.h"

#include <QObject>
#include <QPointer>

#include <memory>
#include <optional>
#include <vector>

class QTimer;

namespace dextra::play {

enum class OutputState { None, Connected, Reconnecting };

/**
 * The running game: inputs → GameEngine → HandOutput, with latency measurement, the latency
 * CSV and recovery. Lives in one thread with an event loop (the GUI thread, or the CLI's);
 * the bus output's transactions are synchronous and short (≤ the bus timeout per servo).
 *
 * Recovery: when the output fails (unplugged, simulator disconnected), the session closes
 * it, keeps voting without throwing, and calls open() every reconnectInterval; open() puts
 * the hand in its torque-safe state, and the next throw switches torque on again.
 */
class PlaySession : public QObject
{
    Q_OBJECT
public:
    struct Options
    {
        double reconnectInterval = 0.5; ///< s between reconnect attempts
        int pollIntervalMs = 1;         ///< event-loop interval of encoder polls (0 = every turn)
        int histogramBins = 40;
        double histogramBinWidth = 0.005; ///< s
    };

    explicit PlaySession(QObject *parent = nullptr);
    ~PlaySession() override;

    Status setGameOptions(const GameOptions &options);
    const GameOptions &gameOptions() const { return m_engine.options(); }
    void setOptions(const Options &o);
    const Options &options() const { return m_options; }

    /// Connects an input (not owned; disconnected when it is destroyed).
    void addInput(PredictionInput *input);
    void removeInput(PredictionInput *input);
    std::vector<PredictionInput *> inputs() const;

    /// Takes the output; it is opened by start() (or right away if the session runs).
    void setOutput(std::unique_ptr<HandOutput> output);
    HandOutput *output() const { return m_output.get(); }
    OutputState outputState() const { return m_state; }
    QString outputMessage() const { return m_stateMessage; }

    /// Opens the output (a failure starts the reconnect loop, and is returned) and starts
    /// the inputs.
    Status start();
    /// Stops the inputs, puts the hand in its safe state and closes the output.
    void stop();
    bool isRunning() const { return m_running; }

    Status openLatencyLog(const QString &path, const QStringList &comments = {});
    void closeLatencyLog() { m_log.close(); }

    const GameEngine &engine() const { return m_engine; }
    /// A new game: score, history, window, latencies.
    void resetGame();

    const std::vector<ThrowLatency> &latencies() const { return m_latencies; }
    const LatencyStats &commandLatency() const { return m_commandStats; }
    const LatencyStats &arrivalLatency() const { return m_arrivalStats; }
    const LatencyStats &totalLatency() const { return m_totalStats; }
    /// Throws still waiting for arrival (0 or 1).
    bool throwInFlight() const { return m_inFlight.has_value(); }
    std::uint64_t reconnects() const { return m_reconnects; }
    std::uint64_t outputErrors() const { return m_outputErrors; }

    /// Feeds one prediction as if an input had sent it (tests, GUI buttons).
    void feed(const Prediction &p);

Q_SIGNALS:
    void predictionAccepted(const dextra::play::Prediction &p);
    void voteChanged();
    void throwMade(const dextra::play::Throw &t);
    /// A throw's timing is complete (arrived, superseded, timed out, not sent).
    void latencyMeasured(const dextra::play::ThrowLatency &l);
    void outputStateChanged(dextra::play::OutputState state, const QString &message);
    void inputRejected(const QString &reason);
    void errorOccurred(const QString &message);

private:
    void onPrediction(const Prediction &p);
    void handleThrow(const Throw &t);
    void armHoldOff();
    void pollOutput();
    void finishInFlight();
    void record(ThrowLatency l);
    void outputFailed(const QString &why);
    void tryReconnect();
    void setState(OutputState s, const QString &message);

    Options m_options;
    GameEngine m_engine;
    std::vector<QPointer<PredictionInput>> m_inputs;
    std::unique_ptr<HandOutput> m_output;
    OutputState m_state = OutputState::None;
    QString m_stateMessage;
    bool m_running = false;
    QTimer *m_pollTimer;
    QTimer *m_holdOffTimer;
    QTimer *m_reconnectTimer;
    LatencyLogWriter m_log;
    std::optional<ThrowLatency> m_inFlight;
    std::vector<ThrowLatency> m_latencies;
    LatencyStats m_commandStats;
    LatencyStats m_arrivalStats;
    LatencyStats m_totalStats;
    std::uint64_t m_reconnects = 0;
    std::uint64_t m_outputErrors = 0;
};

} // namespace dextra::play

Q_DECLARE_METATYPE(dextra::play::Prediction)
Q_DECLARE_METATYPE(dextra::play::Throw)
Q_DECLARE_METATYPE(dextra::play::ThrowLatency)
