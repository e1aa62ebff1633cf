// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/design/operatingpoint.h"
#include "dextra/play/playsession.h"

#include <QPointer>
#include <QWidget>

#include <memory>

class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QSpinBox;
class QTimer;

namespace dextra {

class HandConnection;

namespace play {
class KeyPredictionInput;
class ReplayPredictionInput;
class UdpPredictionInput;
} // namespace play

class LatencyHistogram;
class SymbolDisplay;

/**
 * The Play workspace: rock-paper-scissors against the hand.
 *
 * Big live displays of the human's detected symbol, the vote window and the hand's answer;
 * policy, window, majority rule, hold-off and confidence controls; score, history, the
 * latency histogram and the input counters (malformed and unknown messages are counted and
 * shown, never acted on). Inputs: the keyboard (R/P/S, always on while the workspace has
 * focus), UDP (message format in dextra/play/message.h) and replay of a prediction log.
 * Outputs: the simulated hand (default), the servo bus on a serial port, or the published
 * gesture firmware on its serial port — the same PlaySession drives all three.
 *
 * Exhibition mode: the window goes full screen, the controls hide, the symbols grow; the
 * session reconnects on its own after a disconnect (the hand comes back torque-off), and an
 * idle animation plays after the idle timeout. Esc leaves it.
 *
 * It owns its session, inputs and output. The servos' poses are the design's operating point
 * (setOperatingPoint), the one Control calibrates at and the firmware header exports. The
 * simulated hand and the servo bus are the program's one HandConnection (setHandConnection):
 * a throw's transactions run on its bus thread (ConnectionHandOutput), beside whatever the
 * other workspaces do with the hand, and connecting Play connects the link only if it is
 * down. Lives in the GUI thread.
 */
class PlayWorkspace : public QWidget
{
    Q_OBJECT
public:
    explicit PlayWorkspace(QWidget *parent = nullptr);
    ~PlayWorkspace() override;

    /// Where the throws go: the design's operating point (the motors' poses); none: `whyNone`
    /// says why the design gives no poses, and connecting is refused with it. Applied at the
    /// next connect. Default: the built hand (Table III, default calibrations).
    void setOperatingPoint(const std::optional<OperatingPoint> &op, const QString &whyNone = {});
    /// The program's one link to the hand (not owned): "sim" and "bus" go through it.
    void setHandConnection(HandConnection *connection);

    /// Chooses the panel's output: `kind` "sim", "bus" or "gesture", `port` for the last two
    /// (e.g. a kiosk started with a port). Returns false for an unknown kind. Does not connect.
    /// Without a shared HandConnection the servo bus is a serial port only one owner can
    /// open: the Control workspace must not hold it while Play uses it.
    bool setOutputSelection(const QString &kind, const QString &port = {});
    /// Connects the output chosen in the panel (simulated hand, bus port, gesture port).
    void connectOutput();
    /// Uses `output` instead (tests; a caller with its own transport).
    void connectOutput(std::unique_ptr<play::HandOutput> output);
    void disconnectOutput();

    /// Listens for UDP predictions on `port` (0 picks a free one: udpPort()).
    Status listenUdp(quint16 port);
    void stopUdp();
    quint16 udpPort() const;
    Status startReplay(const QString &path, double speed = 1.0);

    void setExhibitionMode(bool on);
    bool exhibitionMode() const { return m_exhibition; }
    /// Seconds without predictions before the idle animation starts (> 0).
    void setIdleTimeout(double seconds);
    bool idleAnimating() const;

    play::PlaySession &session() { return *m_session; }
    play::KeyPredictionInput &keys() { return *m_keys; }
    /// The big displays (tests, screenshots).
    const SymbolDisplay &humanDisplay() const { return *m_human; }
    const SymbolDisplay &handDisplay() const { return *m_hand; }
    QString scoreText() const;
    QString stateText() const;
    QString countersText() const;

Q_SIGNALS:
    /// The lead's main window may hide its own chrome (menus, tabs) in exhibition mode.
    void exhibitionModeChanged(bool on);
    void statusMessage(const QString &text);

protected:
    void keyPressEvent(QKeyEvent *event) override;

private:
    QWidget *buildControls();
    void applyGameOptions();
    void refresh();
    void scheduleRefresh();
    void onThrow(const play::Throw &t);
    void onLatency(const play::ThrowLatency &l);
    void onState(play::OutputState s, const QString &message);
    void onPrediction(const play::Prediction &p);
    void idleTick();
    void applyExhibitionLook();
    void loadSettings();
    void saveSettings() const;

    std::unique_ptr<play::PlaySession> m_session;
    play::KeyPredictionInput *m_keys;
    play::UdpPredictionInput *m_udp = nullptr;
    play::ReplayPredictionInput *m_replay = nullptr;
    std::optional<OperatingPoint> m_operatingPoint; ///< the built hand's until the window's design says otherwise
    QString m_noOperatingPoint;
    QPointer<HandConnection> m_handConnection;
    bool m_connectWhenLinked = false; ///< connectOutput() waits for the shared link to come up
    bool m_exhibition = false;
    double m_idleTimeout = 30;

    SymbolDisplay *m_human;
    SymbolDisplay *m_vote;
    SymbolDisplay *m_hand;
    QLabel *m_windowStrip;
    QLabel *m_score;
    QLabel *m_state;
    QLabel *m_counters;
    QLabel *m_latencyText;
    QListWidget *m_history;
    LatencyHistogram *m_histogram;
    QWidget *m_controls;
    QWidget *m_details;
    QComboBox *m_policy;
    QSpinBox *m_window;
    QComboBox *m_rule;
    QSpinBox *m_holdOff;
    QDoubleSpinBox *m_beatProbability;
    QDoubleSpinBox *m_minConfidence;
    QSpinBox *m_udpPort;
    QPushButton *m_udpListen;
    QComboBox *m_outputKind;
    QLineEdit *m_port;
    QPushButton *m_connect;
    QSpinBox *m_idleSeconds;
    QTimer *m_refreshTimer;
    QTimer *m_idleTimer;
    QTimer *m_animationTimer;
    int m_animationStep = 0;
    QString m_lastRejected;
};

} // namespace dextra
