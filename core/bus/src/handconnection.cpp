// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/bus/handconnection.h"

#include <QEventLoop>
#include <QTimer>

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>

namespace dextra {

HandConnection::HandConnection(LinkFactory links, QObject *parent)
    : QObject(parent)
    , m_thread(new BusThread(std::move(links), this))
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
    submit(BusPriority::Safety, [port, baud](BusSession &s) { (void)s.connectBus(port, baud); }, QStringLiteral("connection"));
}

void HandConnection::reconnect()
{
    if (!m_port.isEmpty() && !m_connected && !m_connecting)
        connectTo(m_port, m_baud);
}

bool HandConnection::call(BusPriority priority, BusWorker::Job job, double timeoutSeconds, const QString &source) const
{
    struct Done
    {
        std::mutex mutex;
        std::condition_variable cv;
        bool done = false;
    };
    auto done = std::make_shared<Done>();
    submit(priority, [done, job = std::move(job)](BusSession &s) {
        job(s);
        const std::lock_guard lock(done->mutex);
        done->done = true;
        done->cv.notify_all();
    }, source);
    std::unique_lock lock(done->mutex);
    return done->cv.wait_for(lock, std::chrono::duration<double>(timeoutSeconds), [&] { return done->done; });
}

Status HandConnection::connectAndWait(const QString &port, int baud, double timeoutSeconds)
{
    QEventLoop loop;
    QString why = tr("%1: no answer from the bus thread").arg(port);
    const auto c = connect(this, &HandConnection::stateChanged, &loop, [&](bool up, const QString &text) {
        why = up ? QString() : text;
        loop.quit();
    });
    QTimer::singleShot(int(timeoutSeconds * 1000), &loop, &QEventLoop::quit);
    connectTo(port, baud);
    loop.exec();
    disconnect(c);
    if (m_connected)
        return Ok{};
    return Error{why};
}

std::shared_ptr<BusMonitor> HandConnection::startMonitor(std::size_t capacity)
{
    auto monitor = std::make_shared<BusMonitor>(capacity);
    submit(BusPriority::Safety, [monitor](BusSession &s) { s.setMonitor(monitor); });
    return monitor;
}

void HandConnection::stopMonitor()
{
    submit(BusPriority::Safety, [](BusSession &s) { s.setMonitor(nullptr); });
}

void HandConnection::disconnectFrom()
{
    m_connecting = false;
    submit(BusPriority::Safety, [](BusSession &s) { s.disconnectBus(); }, QStringLiteral("connection"));
}

} // namespace dextra
