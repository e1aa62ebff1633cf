// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/common/result.h"

#include <QByteArray>
#include <QElapsedTimer>
#include <QString>

#include <memory>
#include <vector>

class QIODevice;
class QSerialPort;

namespace dextra {

/**
 * A byte link to the servo bus, used from one thread only (the bus thread: see BusWorker).
 * Blocking by design: read() waits at most its timeout, so a missing servo costs a bounded
 * time and the bus thread never hangs. Times are seconds on the transport's own monotonic
 * clock (now()): the wall clock for a serial port, a virtual clock for the simulator in
 * tests, so a logger or speed test written against this interface runs unchanged on both.
 */
class Transport
{
public:
    virtual ~Transport() = default;

    virtual Status open() = 0;
    virtual void close() = 0;
    virtual bool isOpen() const = 0;
    /// Queues bytes for the wire. Error when the link is gone (unplugged, closed).
    virtual Status write(const QByteArray &bytes) = 0;
    /// Bytes that arrive within `timeout` seconds (returns as soon as some are there; empty
    /// on timeout). Error when the link is gone.
    virtual Result<QByteArray> read(double timeout) = 0;
    /// Monotonic time, s.
    virtual double now() const = 0;
    /// Waits until now() ≥ t.
    virtual void waitUntil(double t) = 0;
    /// Changes the line's baud rate while open (scanning across rates). Not every link can.
    virtual Status setBaud(int baud);
    /// The line's baud rate now, for wire times; 0 when the link does not know it.
    virtual int baud() const { return 0; }
    /// "/dev/ttyACM0 at 1000000 baud", "simulated hand".
    virtual QString description() const = 0;
};

/// Sleeps `seconds` (nothing when ≤ 0): the wall-clock part of a wait.
void sleepSeconds(double seconds);

/// Called by every transport of the process before it writes (serial ports and the simulated
/// hand alike); null, the default, for none. A test installs one that checks no bus transaction
/// runs on the GUI thread. Set it before the bus is used.
using TransportWriteHook = void (*)();
void setTransportWriteHook(TransportWriteHook hook);
/// The installed hook, called by Transport implementations' write().
void callTransportWriteHook();

/// The last part of a wall-clock wait for a deadline that is yield-spun rather than slept: a
/// plain sleep overshoots by the scheduler's slack, which shows up as jitter in a 1 kHz log.
inline constexpr double kWaitSpinSeconds = 300e-6;

/**
 * Any QIODevice (a QSerialPort, a pty opened as a serial port, a socket) as a Transport.
 * Does not own the device. The device must live in the calling thread.
 */
class QIODeviceTransport : public Transport
{
public:
    explicit QIODeviceTransport(QIODevice *device, QString description = {});

    Status open() override;
    void close() override;
    bool isOpen() const override;
    Status write(const QByteArray &bytes) override;
    Result<QByteArray> read(double timeout) override;
    double now() const override;
    void waitUntil(double t) override;
    QString description() const override { return m_description; }

protected:
    QIODevice *m_device;
    QString m_description;
    QElapsedTimer m_clock;
};

/// A serial port found on this machine.
struct PortInfo
{
    QString name;          ///< "ttyACM0"
    QString location;      ///< "/dev/ttyACM0": what --port takes
    QString description;   ///< "USB Single Serial"
    QString manufacturer;
    int vendorId = -1;     ///< −1 if unknown
    int productId = -1;
    /// A hint for the user, e.g. the FTDI latency timer (docs/protocol.md §7.4); may be empty.
    QString advice;
};

/// QSerialPortInfo listing, sorted by name.
std::vector<PortInfo> availablePorts();

struct PortSettings
{
    QString port;              ///< device path or name
    int baud = 1000000;        ///< the ST3025 factory default
};

/// A QSerialPort (8N1, no flow control) as a Transport; owns the port. Create it in the
/// thread that uses it.
class SerialTransport : public QIODeviceTransport
{
public:
    explicit SerialTransport(PortSettings settings);
    ~SerialTransport() override;

    Status open() override;
    Status setBaud(int baud) override;
    int baud() const override { return m_settings.baud; }
    const PortSettings &settings() const { return m_settings; }

private:
    std::unique_ptr<QSerialPort> m_port;
    PortSettings m_settings;
};

} // namespace dextra
