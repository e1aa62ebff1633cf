// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/design/operatingpoint.h"
#include "dextra/bus/arrival.h"
#include "dextra/bus/buscontroller.h"
#include "dextra/play/symbol.h"
#include "dextra/common/result.h"

#include <QPointer>
#include <QString>

#include <array>
#include <memory>
#include <optional>
#include <vector>

class QIODevice;

namespace dextra {
class HandConnection;
}

namespace dextra::play {

/// The goals that show `s` on the hand at `op` (motor 1 = index 0): each motor extended or
/// flexed onto the palm.
std::vector<GoalCommand> goalsFor(const OperatingPoint &op, Symbol s);

/**
 * Where the game's throws go. One interface for the servo bus, the simulated hand and the
 * gesture firmware, so the same game code drives all three. Used from one thread.
 */
class HandOutput
{
public:
    virtual ~HandOutput() = default;

    /// Opens the link and puts the hand in its safe state (torque off / paper).
    virtual Status open() = 0;
    /// Safe state if possible, then closes; idempotent.
    virtual void close() = 0;
    virtual bool isOpen() const = 0;
    /// Sends the command for `s`. Error: refused (soft limits) or the link failed; after a
    /// link failure isOpen() is false.
    virtual Status show(Symbol s) = 0;
    /// Torque off (bus) / open hand (firmware).
    virtual Status safeState() = 0;
    /// "sim", "bus", "gesture"
    virtual QString kind() const = 0;
    virtual QString description() const = 0;

    /// True when poll() can tell arrival (encoders).
    virtual bool tracksArrival() const { return false; }
    /// One encoder poll after show(): the arrival once the pose is reached, else nullopt.
    /// Error when the link failed.
    virtual Result<std::optional<Arrival>> poll() { return std::optional<Arrival>{}; }
    /// The output's clock (s) and the time the last command was sent on it.
    virtual double now() const = 0;
    virtual double lastCommandTime() const = 0;
    /// For an output that queues its commands: the time from show() until the last command
    /// was sent, once known (the session adds it to the time to command).
    virtual std::optional<double> commandDelay() const { return std::nullopt; }
};

/// How a throw's arrival is told from the encoders, and how often they are read.
struct BusOutputOptions
{
    double pollInterval = 0.002; ///< s between encoder polls while a throw is in flight
    ArrivalOptions arrival;
};

/**
 * The hand through the program's one HandConnection (the bus thread), so Play shares the
 * link with every other workspace and none of its transactions runs in the caller's thread:
 * show() and poll() only queue requests (BusPriority::Motion) and return at once; poll()
 * takes the replies that have come in. The bus enforces the soft limits as for every
 * other command: a refused pose moves nothing and its error is what the next poll() returns.
 * While the connection's logger runs, its newest row serves as the encoder reading.
 *
 * open() needs the connection up (with `reconnect`, it asks the connection to connect again
 * to its last port, and a later open() succeeds: the kiosk's recovery); it switches torque
 * off. close() switches torque off and leaves the link open for the others. Clock:
 * monotonicSeconds(). lastCommandTime() is when the goals were written on the bus;
 * commandDelay() the time from show() to then (the wait for the bus included).
 */
class ConnectionHandOutput : public HandOutput
{
public:
    ConnectionHandOutput(HandConnection &connection, OperatingPoint operatingPoint, BusOutputOptions options = {},
                         bool reconnect = false);
    ~ConnectionHandOutput() override;

    Status open() override;
    void close() override;
    bool isOpen() const override;
    Status show(Symbol s) override;
    Status safeState() override;
    QString kind() const override;
    QString description() const override;
    bool tracksArrival() const override { return true; }
    Result<std::optional<Arrival>> poll() override;
    double now() const override;
    double lastCommandTime() const override;
    std::optional<double> commandDelay() const override;

    const OperatingPoint &operatingPoint() const { return m_operatingPoint; }
    /// Whether open() asks the connection to connect again (the kiosk) or only uses it.
    void setReconnect(bool on) { m_reconnect = on; }

    struct Shared; ///< what the bus thread reports back (mutex-protected)

private:
    void requestPositions();

    bool linkUp() const;

    QPointer<HandConnection> m_connection; ///< it may go first: then the output is closed
    OperatingPoint m_operatingPoint;
    BusOutputOptions m_options;
    bool m_reconnect;
    bool m_open = false;
    bool m_torqueOn = false;
    bool m_inFlight = false;
    bool m_tracking = false;
    double m_submitted = 0;
    double m_lastRead = 0;
    std::vector<int> m_goalSteps;
    ArrivalTracker m_arrival;
    std::shared_ptr<Shared> m_shared;
};

/**
 * The published ESP32 gesture firmware: one byte per throw, '1' paper, '2' scissors,
 * '3' rock (no newline), 115200 baud. The firmware reports nothing back, so there is no
 * arrival time. Safe state: '1' (open hand, tendons slack). Many ESP32 boards reset when
 * the port is opened (DTR/RTS auto-reset) and boot for about a second: the first byte after
 * open() may be lost, which only affects that safe '1'.
 */
class GestureOutput : public HandOutput
{
public:
    static constexpr int kBaud = 115200;

    /// A QSerialPort on `port` at 115200 8N1 (owned).
    explicit GestureOutput(const QString &port);
    /// Any QIODevice (a QBuffer or pty in tests); not owned, opened write-only if closed.
    explicit GestureOutput(QIODevice *device, QString description = QStringLiteral("gesture device"));
    ~GestureOutput() override;

    Status open() override;
    void close() override;
    bool isOpen() const override;
    Status show(Symbol s) override;
    Status safeState() override;
    QString kind() const override { return QStringLiteral("gesture"); }
    QString description() const override { return m_description; }
    double now() const override;
    double lastCommandTime() const override { return m_commandTime; }

private:
    Status writeByte(char c);

    std::unique_ptr<QIODevice> m_owned;
    QIODevice *m_device;
    QString m_description;
    double m_commandTime = 0;
    bool m_failed = false;
};

} // namespace dextra::play
