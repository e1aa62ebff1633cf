// SPDX-License-Identifier: GPL-3.0-or-later
#include "dextra/play/handoutput.h"

#include "dextra/bus/handconnection.h"
#include "dextra/bus/stsprotocol.h"
#include "dextra/play/game.h"

#include <QCoreApplication>
#include <QSerialPort>
#include <QStringList>

#include <cmath>
#include <cstdlib>
#include <mutex>

namespace dextra::play {

std::vector<GoalCommand> goalsFor(const OperatingPoint &op, Symbol s)
{
    const HandShape shape = shapeOf(s);
    std::vector<GoalCommand> goals;
    for (std::size_t i = 0; i < op.poses.size(); ++i) {
        const MotorPoses &m = op.poses[i];
        goals.push_back({m.id, shape.flexed(int(i)) ? m.flexion : m.extension});
    }
    return goals;
}

// ---- ConnectionHandOutput -------------------------------------------------------------------

namespace {
const QString kPlaySource = QStringLiteral("play"); // the sender's name in the bus monitor
}

struct ConnectionHandOutput::Shared
{
    std::mutex mutex;
    std::uint64_t command = 0;      ///< the show() the reply below belongs to
    bool commandDone = false;
    Status commandStatus = Ok{};
    double commandTime = 0;         ///< monotonicSeconds() when the goals were written
    double commandDelay = 0;        ///< s from show() to the goals written
    bool readPending = false;
    bool readDone = false;
    Status readStatus = Ok{};
    double readTime = 0;            ///< monotonicSeconds() of the reading
    std::vector<int> positions;
};

ConnectionHandOutput::ConnectionHandOutput(HandConnection &connection, OperatingPoint operatingPoint,
                                           BusOutputOptions options, bool reconnect)
    : m_connection(&connection)
    , m_operatingPoint(std::move(operatingPoint))
    , m_options(options)
    , m_reconnect(reconnect)
    , m_arrival(options.arrival)
    , m_shared(std::make_shared<Shared>())
{
}

ConnectionHandOutput::~ConnectionHandOutput()
{
    close();
}

bool ConnectionHandOutput::linkUp() const
{
    return m_connection && m_connection->isConnected();
}

QString ConnectionHandOutput::kind() const
{
    return m_connection && m_connection->port() == QLatin1String("sim") ? QStringLiteral("sim") : QStringLiteral("bus");
}

QString ConnectionHandOutput::description() const
{
    return linkUp() ? m_connection->description() : QCoreApplication::translate("dextra", "the hand's connection");
}

double ConnectionHandOutput::now() const
{
    return monotonicSeconds();
}

double ConnectionHandOutput::lastCommandTime() const
{
    const std::lock_guard lock(m_shared->mutex);
    return m_shared->commandTime;
}

std::optional<double> ConnectionHandOutput::commandDelay() const
{
    const std::lock_guard lock(m_shared->mutex);
    if (!m_shared->commandDone)
        return std::nullopt;
    return m_shared->commandDelay;
}

bool ConnectionHandOutput::isOpen() const
{
    return m_open && linkUp();
}

Status ConnectionHandOutput::open()
{
    m_inFlight = false;
    if (!linkUp()) {
        m_open = false;
        if (m_reconnect && m_connection)
            m_connection->reconnect();
        return Error{QCoreApplication::translate("dextra", "The hand is not connected.")};
    }
    m_open = true;
    return safeState();
}

void ConnectionHandOutput::close()
{
    if (isOpen())
        (void)safeState(); // the link stays: it is not this output's to close
    m_open = false;
    m_inFlight = false;
}

Status ConnectionHandOutput::safeState()
{
    if (!isOpen())
        return Error{QCoreApplication::translate("dextra", "%1: not connected").arg(description())};
    m_inFlight = false;
    m_torqueOn = false;
    std::vector<int> ids;
    for (const MotorPoses &m : m_operatingPoint.poses)
        ids.push_back(m.id);
    m_connection->submit(BusPriority::Safety, [ids](BusSession &w) {
        for (int id : ids)
            if (!w.transact([id](BusController &bus) { return bus.setTorque(id, false); }))
                return;
    }, kPlaySource);
    return Ok{};
}

Status ConnectionHandOutput::show(Symbol s)
{
    if (!isOpen())
        return Error{QCoreApplication::translate("dextra", "%1: not connected").arg(description())};
    const std::vector<GoalCommand> goals = goalsFor(m_operatingPoint, s);
    const bool torqueFirst = !m_torqueOn;
    m_torqueOn = true;
    m_submitted = monotonicSeconds();
    m_lastRead = m_submitted;
    m_goalSteps.clear();
    for (const GoalCommand &g : goals)
        m_goalSteps.push_back(g.step);
    std::uint64_t command = 0;
    {
        const std::lock_guard lock(m_shared->mutex);
        command = ++m_shared->command;
        m_shared->commandDone = false;
        m_shared->readDone = false;
    }
    const double submitted = m_submitted;
    m_connection->submit(BusPriority::Motion, [shared = m_shared, goals, torqueFirst, command, submitted](BusSession &w) {
        const Status st = w.transact([&](BusController &bus) -> Status {
            // Checked before anything is sent (torque on included): a refused pose moves nothing.
            for (const GoalCommand &g : goals)
                if (Status c = bus.checkGoal(g.id, g.step); !c)
                    return c;
            if (torqueFirst)
                for (const GoalCommand &g : goals)
                    if (Status t = bus.setTorque(g.id, true); !t)
                        return t;
            return bus.setGoals(goals);
        });
        if (st) {
            QStringList event;
            for (const GoalCommand &g : goals)
                event << QStringLiteral("goal %1 %2").arg(g.id).arg(g.step);
            w.logEvent(event.join(QStringLiteral("; "))); // as the Control workspace's goals are
        }
        const std::lock_guard lock(shared->mutex);
        if (shared->command != command)
            return; // a newer throw superseded this one
        shared->commandDone = true;
        shared->commandStatus = st;
        shared->commandTime = monotonicSeconds();
        shared->commandDelay = shared->commandTime - submitted;
    }, kPlaySource);
    m_inFlight = true;
    m_tracking = false;
    return Ok{};
}

void ConnectionHandOutput::requestPositions()
{
    std::vector<int> ids;
    for (const MotorPoses &m : m_operatingPoint.poses)
        ids.push_back(m.id);
    {
        const std::lock_guard lock(m_shared->mutex);
        m_shared->readPending = true;
        m_shared->readDone = false;
    }
    const double maxAge = m_options.pollInterval;
    m_connection->submit(BusPriority::Motion, [shared = m_shared, ids, maxAge](BusSession &w) {
        auto r = w.presentPositions(ids, maxAge);
        const double t = monotonicSeconds();
        const std::lock_guard lock(shared->mutex);
        shared->readPending = false;
        shared->readDone = true;
        shared->readStatus = r ? Status(Ok{}) : Status(r.error());
        if (r) {
            shared->readTime = t - r->first;
            shared->positions = r->second;
        }
    }, kPlaySource);
}

Result<std::optional<Arrival>> ConnectionHandOutput::poll()
{
    if (!m_inFlight)
        return std::optional<Arrival>{};
    if (!isOpen()) {
        m_inFlight = false;
        return Error{QCoreApplication::translate("dextra", "%1: not connected").arg(description())};
    }
    const double t = monotonicSeconds();
    bool readDone = false;
    bool readPending = false;
    Status readStatus = Ok{};
    std::vector<int> positions;
    double readTime = 0;
    {
        const std::lock_guard lock(m_shared->mutex);
        if (!m_shared->commandDone) {
            // The bus is busy with a longer request (a scan): the throw waits, but not for ever.
            if (t - m_submitted >= m_options.arrival.timeout) {
                m_inFlight = false;
                return std::optional<Arrival>(Arrival{t, false, true});
            }
            return std::optional<Arrival>{};
        }
        if (!m_shared->commandStatus) {
            m_inFlight = false;
            return m_shared->commandStatus.error();
        }
        if (!m_tracking) {
            m_arrival.start(m_goalSteps, m_shared->commandTime);
            m_tracking = true;
        }
        readPending = m_shared->readPending;
        readDone = m_shared->readDone;
        if (readDone) {
            m_shared->readDone = false;
            readStatus = m_shared->readStatus;
            positions = m_shared->positions;
            readTime = m_shared->readTime;
        }
    }
    if (readDone) {
        if (!readStatus && !linkUp()) {
            m_inFlight = false;
            return readStatus.error();
        }
        // A reading from before the command says nothing about this throw.
        if (readTime >= lastCommandTime()) {
            const std::optional<Arrival> a = m_arrival.observe(readTime, readStatus ? &positions : nullptr);
            if (a) {
                m_inFlight = false;
                return a;
            }
        }
    }
    if (!readPending && t >= m_lastRead + m_options.pollInterval) {
        m_lastRead = t;
        requestPositions();
    }
    return std::optional<Arrival>{};
}

// ---- GestureOutput --------------------------------------------------------------------------

GestureOutput::GestureOutput(const QString &port)
    : m_owned(std::make_unique<QSerialPort>(port))
    , m_device(m_owned.get())
    , m_description(QStringLiteral("gesture firmware on %1 at %2 baud").arg(port).arg(kBaud))
{
}

GestureOutput::GestureOutput(QIODevice *device, QString description)
    : m_device(device)
    , m_description(std::move(description))
{
}

GestureOutput::~GestureOutput()
{
    if (m_owned)
        close();
}

Status GestureOutput::open()
{
    m_failed = false;
    if (auto *port = qobject_cast<QSerialPort *>(m_device)) {
        if (port->isOpen())
            port->close();
        port->setBaudRate(kBaud);
        port->setDataBits(QSerialPort::Data8);
        port->setParity(QSerialPort::NoParity);
        port->setStopBits(QSerialPort::OneStop);
        port->setFlowControl(QSerialPort::NoFlowControl);
        if (!port->open(QIODevice::ReadWrite))
            return Error{QCoreApplication::translate("dextra", "%1: cannot open (%2)").arg(port->portName(), port->errorString())};
        // Whatever the firmware prints (boot messages, debug) is read and dropped, so the
        // port's read buffer cannot grow without bound during a long exhibition.
        QObject::disconnect(port, &QSerialPort::readyRead, nullptr, nullptr);
        QObject::connect(port, &QSerialPort::readyRead, port, [port] { port->readAll(); });
    } else if (!m_device->isOpen() && !m_device->open(QIODevice::WriteOnly)) {
        return Error{QCoreApplication::translate("dextra", "%1: cannot open (%2)").arg(m_description, m_device->errorString())};
    }
    return safeState();
}

void GestureOutput::close()
{
    if (m_device->isOpen() && !m_failed)
        (void)safeState();
    if (m_owned && m_device->isOpen())
        m_device->close();
}

bool GestureOutput::isOpen() const
{
    return !m_failed && m_device->isOpen() && m_device->isWritable();
}

double GestureOutput::now() const
{
    return monotonicSeconds();
}

Status GestureOutput::writeByte(char c)
{
    if (!isOpen())
        return Error{QCoreApplication::translate("dextra", "%1: not connected").arg(m_description)};
    if (m_device->write(&c, 1) != 1) {
        m_failed = true;
        return Error{QCoreApplication::translate("dextra", "%1: write failed (%2)").arg(m_description, m_device->errorString())};
    }
    if (auto *port = qobject_cast<QSerialPort *>(m_device)) {
        // Hand the byte to the driver now instead of at the next event-loop turn.
        port->flush();
        if (port->error() != QSerialPort::NoError && port->error() != QSerialPort::TimeoutError) {
            m_failed = true;
            return Error{QCoreApplication::translate("dextra", "%1: %2").arg(m_description, port->errorString())};
        }
    }
    m_commandTime = monotonicSeconds();
    return Ok{};
}

Status GestureOutput::show(Symbol s)
{
    return writeByte(firmwareCommand(s));
}

Status GestureOutput::safeState()
{
    return writeByte(firmwareCommand(Symbol::Paper));
}

} // namespace dextra::play
