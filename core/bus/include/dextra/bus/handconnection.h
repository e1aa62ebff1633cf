// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/bus/busworker.h"

#include <QObject>
#include <QString>

namespace dextra {

/**
 * The one link to the hand in a program: the only owner of the servo bus (a BusWorker in its
 * own thread), shared by every part that talks to the hand — the Control workspace, the
 * calibration wizard, Play, the Design workspace's live twin, the CLI's kiosk. Each sends its
 * requests through submit() with its priority (BusPriority); the bus runs one at a time.
 * Connecting and disconnecting happen here only, so every user sees the same state, and
 * nothing that uses the link can close it for the others.
 *
 * Lives in the thread that created it (the GUI thread); its state follows the worker's
 * connected()/disconnected() signals. Destruction disconnects (torque off) and joins.
 */
class HandConnection : public QObject
{
    Q_OBJECT

public:
    /// `links` makes the link a port name stands for (serial ports only by default; the
    /// program adds "sim", the simulated hand: sim::linkFactory()).
    explicit HandConnection(LinkFactory links = serialLink, QObject *parent = nullptr);
    ~HandConnection() override;

    /// The worker in the bus thread: connect to its signals; call it through submit() only.
    BusWorker *worker() const { return m_thread->worker(); }
    /// Thread-safe (BusWorker::submit()); `source` names the sender in the bus monitor.
    void submit(BusPriority priority, BusWorker::Job job, const QString &source = {}) const
    {
        worker()->submit(priority, std::move(job), source);
    }
    /// Shows every frame on the link from now on to a new monitor of `capacity` frames.
    std::shared_ptr<BusMonitor> startMonitor(std::size_t capacity = 10000);
    void stopMonitor();
    /// Runs `job` on the bus and waits up to `timeoutSeconds` for it, without an event loop
    /// (a command-line tool before its loop starts). False on a timeout; the job then still
    /// runs later, so it must capture what it touches by value.
    bool call(BusPriority priority, BusWorker::Job job, double timeoutSeconds, const QString &source = {}) const;
    /// Connects and waits, processing events, for the outcome (up to `timeoutSeconds`):
    /// Error with the reason when the link did not come up.
    Status connectAndWait(const QString &port, int baud, double timeoutSeconds);

    /// "sim" (the simulated hand) or a serial port; a link already open is closed first.
    void connectTo(const QString &port, int baud = 1000000);
    /// Connects again to the last port and baud (after the link was lost); nothing if none.
    void reconnect();
    void disconnectFrom();
    /// Thread-safe: pre-empts every waiting request and aborts a long one.
    void emergencyStop() const { worker()->requestEmergencyStop(); }

    bool isConnected() const { return m_connected; }
    /// A connect was asked for and has not been answered yet.
    bool isConnecting() const { return m_connecting; }
    /// The port last asked for ("sim" or a serial port) and its baud rate.
    QString port() const { return m_port; }
    int baud() const { return m_baud; }
    /// What the link is (e.g. "simulated hand"), while connected.
    QString description() const { return m_description; }
    /// How many times the link was opened since construction.
    int connectCount() const { return m_connects; }

Q_SIGNALS:
    /// The link came up (`connected`, `text` = its description) or went down (`text` = why).
    void stateChanged(bool connected, const QString &text);

private:
    BusThread *m_thread;
    QString m_port;
    int m_baud = 1000000;
    QString m_description;
    bool m_connected = false;
    bool m_connecting = false;
    int m_connects = 0;
};

} // namespace dextra
