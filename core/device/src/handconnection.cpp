// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/device/handconnection.h"

namespace dextra {

HandConnection::HandConnection(QObject *parent)
    : QObject(parent)
    , m_thread(new BusThread(this))
{
    connect(worker(), &BusWorker::connected, this, [this](const QString &description) {
        m_connected = true;
        m_connecting = false;
        m_description = description;
        ++m_connects;
        Q_EMIT stateChanged(true, description);
    });
    connect(worker(), &BusWorker::disconnected, this, [this](const QString &why) {
        m_connected = false;
        m_connecting = false;
        m_description.clear();
        Q_EMIT stateChanged(false, why);
    });
    connect(worker(), &BusWorker::baudChanged, this, [this](int baud) { m_baud = baud; });
}

HandConnection::~HandConnection() = default; // BusThread (a child) disconnects and joins

void HandConnection::connectTo(const QString &port, int baud)
{
    m_port = port;
    m_baud = baud;
    m_connecting = true;
    submit(BusPriority::Safety, [port, baud](BusWorker &w) { w.connectBus(port, baud); });
}

void HandConnection::reconnect()
{
    if (!m_port.isEmpty() && !m_connected && !m_connecting)
        connectTo(m_port, m_baud);
}

void HandConnection::disconnectFrom()
{
    m_connecting = false;
    submit(BusPriority::Safety, [](BusWorker &w) { w.disconnectBus(); });
}

} // namespace dextra
