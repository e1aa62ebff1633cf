// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/bus/transport.h"

#include <QCoreApplication>
#include <QIODevice>
#include <QSerialPort>
#include <QSerialPortInfo>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

namespace dextra {

namespace {

/// The port's error when the device behind it vanished: the system's own text ("Inappropriate
/// ioctl for device" for a closed pty) does not say what happened.
QString deviceGone(const QString &description, const QString &systemText)
{
    return QCoreApplication::translate("dextra", "%1: the device went away (unplugged, or the simulator stopped): %2")
        .arg(description, systemText);
}

bool isGone(const QIODevice *device)
{
    const auto *port = qobject_cast<const QSerialPort *>(device);
    return port
           && (port->error() == QSerialPort::ResourceError || port->error() == QSerialPort::ReadError
               || port->error() == QSerialPort::WriteError);
}

} // namespace

namespace {
std::atomic<TransportWriteHook> g_writeHook{nullptr};
} // namespace

void setTransportWriteHook(TransportWriteHook hook)
{
    g_writeHook = hook;
}

void callTransportWriteHook()
{
    if (const TransportWriteHook hook = g_writeHook.load())
        hook();
}

void sleepSeconds(double s)
{
    if (s > 0)
        std::this_thread::sleep_for(std::chrono::duration<double>(s));
}

Status Transport::setBaud(int baud)
{
    return Error{QCoreApplication::translate("dextra", "%1: the baud rate cannot be changed (asked for %2)").arg(description()).arg(baud)};
}

// ---- QIODeviceTransport -------------------------------------------------------------------

QIODeviceTransport::QIODeviceTransport(QIODevice *device, QString description)
    : m_device(device)
    , m_description(std::move(description))
{
    m_clock.start();
}

Status QIODeviceTransport::open()
{
    if (!m_device)
        return Error{QCoreApplication::translate("dextra", "no device")};
    if (!m_device->isOpen() && !m_device->open(QIODevice::ReadWrite))
        return Error{QCoreApplication::translate("dextra", "%1: cannot open: %2").arg(m_description, m_device->errorString())};
    return Ok{};
}

void QIODeviceTransport::close()
{
    if (m_device && m_device->isOpen())
        m_device->close();
}

bool QIODeviceTransport::isOpen() const
{
    return m_device && m_device->isOpen();
}

Status QIODeviceTransport::write(const QByteArray &bytes)
{
    callTransportWriteHook();
    if (!isOpen())
        return Error{QCoreApplication::translate("dextra", "%1: not open").arg(m_description)};
    if (m_device->write(bytes) != bytes.size()) {
        if (isGone(m_device))
            return Error{deviceGone(m_description, m_device->errorString())};
        return Error{QCoreApplication::translate("dextra", "%1: write failed: %2").arg(m_description, m_device->errorString())};
    }
    // Push the bytes out now; a serial port otherwise waits for the event loop.
    while (m_device->bytesToWrite() > 0) {
        if (!m_device->waitForBytesWritten(100)) {
            if (isGone(m_device))
                return Error{deviceGone(m_description, m_device->errorString())};
            return Error{QCoreApplication::translate("dextra", "%1: write timed out: %2").arg(m_description, m_device->errorString())};
        }
    }
    return Ok{};
}

Result<QByteArray> QIODeviceTransport::read(double timeout)
{
    if (!isOpen())
        return Error{QCoreApplication::translate("dextra", "%1: not open").arg(m_description)};
    QByteArray out = m_device->readAll();
    if (!out.isEmpty())
        return out;
    // A serial port only pulls bytes from the OS inside the event loop or waitForReadyRead(),
    // so even read(0) has to ask it once (a zero wait polls without blocking).
    const double deadline = now() + std::max(0.0, timeout);
    for (;;) {
        const double left = deadline - now();
        const int ms = left > 0 ? std::max(1, int(std::ceil(left * 1000))) : 0;
        if (m_device->waitForReadyRead(ms)) {
            out = m_device->readAll();
            if (!out.isEmpty())
                return out;
        } else if (auto *port = qobject_cast<QSerialPort *>(m_device);
                   port && port->error() != QSerialPort::NoError && port->error() != QSerialPort::TimeoutError) {
            if (isGone(port))
                return Error{deviceGone(m_description, port->errorString())};
            return Error{QCoreApplication::translate("dextra", "%1: %2").arg(m_description, port->errorString())};
        }
        if (deadline - now() <= 0)
            break;
    }
    return QByteArray();
}

double QIODeviceTransport::now() const
{
    return double(m_clock.nsecsElapsed()) * 1e-9;
}

void QIODeviceTransport::waitUntil(double t)
{
    sleepSeconds(t - now() - kWaitSpinSeconds);
    while (now() < t)
        std::this_thread::yield();
}

// ---- serial ports -------------------------------------------------------------------------

std::vector<PortInfo> availablePorts()
{
    std::vector<PortInfo> out;
    for (const QSerialPortInfo &i : QSerialPortInfo::availablePorts()) {
        PortInfo p;
        p.name = i.portName();
        p.location = i.systemLocation();
        p.description = i.description();
        p.manufacturer = i.manufacturer();
        if (i.hasVendorIdentifier())
            p.vendorId = i.vendorIdentifier();
        if (i.hasProductIdentifier())
            p.productId = i.productIdentifier();
        if (p.vendorId == 0x0403)
            p.advice = QStringLiteral("FTDI adapter: set its latency timer to 1 ms "
                                      "(/sys/bus/usb-serial/devices/%1/latency_timer) or polling stays near 60 Hz")
                           .arg(p.name);
        out.push_back(p);
    }
    std::sort(out.begin(), out.end(), [](const PortInfo &a, const PortInfo &b) { return a.name < b.name; });
    return out;
}

SerialTransport::SerialTransport(PortSettings settings)
    : QIODeviceTransport(nullptr)
    , m_port(std::make_unique<QSerialPort>())
    , m_settings(std::move(settings))
{
    m_device = m_port.get();
    m_description = QStringLiteral("%1 at %2 baud").arg(m_settings.port).arg(m_settings.baud);
}

SerialTransport::~SerialTransport()
{
    close();
}

Status SerialTransport::open()
{
    if (m_settings.baud <= 0)
        return Error{QCoreApplication::translate("dextra", "baud: must be > 0, got %1").arg(m_settings.baud)};
    m_port->setPortName(m_settings.port);
    if (!m_port->open(QIODevice::ReadWrite))
        return Error{QCoreApplication::translate("dextra", "%1: cannot open: %2").arg(m_settings.port, m_port->errorString())};
    if (!m_port->setBaudRate(m_settings.baud) || !m_port->setDataBits(QSerialPort::Data8)
        || !m_port->setParity(QSerialPort::NoParity) || !m_port->setStopBits(QSerialPort::OneStop)
        || !m_port->setFlowControl(QSerialPort::NoFlowControl)) {
        const QString why = m_port->errorString();
        m_port->close();
        return Error{QCoreApplication::translate("dextra", "%1: cannot set %2 baud 8N1: %3").arg(m_settings.port).arg(m_settings.baud).arg(why)};
    }
    m_port->clear();
    return Ok{};
}

Status SerialTransport::setBaud(int baud)
{
    if (baud <= 0)
        return Error{QCoreApplication::translate("dextra", "baud: must be > 0, got %1").arg(baud)};
    if (!m_port->isOpen())
        return Error{QCoreApplication::translate("dextra", "%1: not open").arg(m_settings.port)};
    if (!m_port->setBaudRate(baud))
        return Error{QCoreApplication::translate("dextra", "%1: cannot set %2 baud: %3").arg(m_settings.port).arg(baud).arg(m_port->errorString())};
    m_port->clear(); // bytes received at the old rate are noise at the new one
    m_settings.baud = baud;
    m_description = QStringLiteral("%1 at %2 baud").arg(m_settings.port).arg(baud);
    return Ok{};
}

} // namespace dextra
