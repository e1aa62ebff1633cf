// SPDX-License-Identifier: GPL-3.0-or-later
// For the Control workspace's widget tests: the workspace on the simulated hand, its panels
// found and clicked, and waits for what the hand does (its samples, its registers).
#pragma once

#include "control/controlworkspace.h"
#include "control/servopanel.h"
#include "simlinks.h"
#include "waitfor.h"

#include "dextra/bus/busworker.h"
#include "dextra/bus/controltable.h"
#include "dextra/bus/handconnection.h"
#include "dextra/bus/session.h"

#include <QCheckBox>
#include <QList>
#include <QMetaObject>
#include <QPointF>
#include <QSignalSpy>
#include <QTest>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <optional>

namespace dextra {

/// Connects the workspace to the simulated hand and waits for the connection.
inline bool connectToSim(ControlWorkspace &w)
{
    QSignalSpy connection(&w, &ControlWorkspace::connectionChanged);
    w.connectToHand(QStringLiteral("sim"));
    return connection.wait(3000);
}

/// The Control workspace on a link of its own whose simulated hand the test can reach.
struct SimControl
{
    test::SimLinks links;
    HandConnection hand{links.factory()};
    ControlWorkspace w{&hand};
};

/// Runs `f` on the simulated hand in the bus thread, and waits for it.
inline void onSimHand(SimControl &c, const std::function<void(sim::SimulatedHand &)> &f)
{
    QMetaObject::invokeMethod(c.w.busWorker(), [&] { f(*c.links.hand()); }, Qt::BlockingQueuedConnection);
}

/// The position the motor's panel shows (its newest sample), -1 before the first.
inline int shownPosition(ControlWorkspace &w, int motor)
{
    return w.servoPanel(motor)->lastPosition();
}

template<typename T = QWidget>
T *named(QWidget *parent, const char *name)
{
    T *found = parent->findChild<T *>(QLatin1String(name));
    EXPECT_TRUE(found) << "no " << name << " in " << parent->objectName().toStdString();
    return found;
}

/// A real click; check boxes on their indicator.
inline void clickOn(QWidget *w)
{
    ASSERT_TRUE(w);
    ASSERT_TRUE(w->isEnabled()) << w->objectName().toStdString();
    const QPoint at = qobject_cast<QCheckBox *>(w) ? QPoint(8, w->height() / 2) : w->rect().center();
    QTest::mouseClick(w, Qt::LeftButton, {}, at);
}

inline bool saidIn(const QSignalSpy &messages, const QString &what)
{
    for (const auto &m : messages)
        if (m.at(0).toString().contains(what))
            return true;
    return false;
}

/// The plot time of the motor's newest sample (the hand's clock), -∞ before the first.
inline double newestSampleTime(ControlWorkspace &w, int motor)
{
    const QList<QPointF> trace = w.plotData(motor);
    return trace.isEmpty() ? -HUGE_VAL : trace.last().x();
}

/// Waits until the motor's samples of the next `seconds` of the hand's own clock have come in
/// and are shown: after them, what did not happen in that time would have shown if it had.
inline bool waitForHandTime(ControlWorkspace &w, int motor, double seconds, int ms = 10000)
{
    const double from = newestSampleTime(w, motor);
    return waitFor([&] { return newestSampleTime(w, motor) >= from + seconds; }, ms);
}

/// Whether the trace (time, position) reaches back `seconds` from its newest point and every
/// point of those last `seconds` holds the newest position.
inline bool heldStill(const QList<QPointF> &trace, double seconds)
{
    if (trace.isEmpty() || trace.last().x() - trace.first().x() < seconds)
        return false;
    const double end = trace.last().x();
    for (qsizetype i = trace.size() - 1; i >= 0 && trace[i].x() >= end - seconds; --i)
        if (trace[i].y() != trace.last().y())
            return false;
    return true;
}

/// Waits until the motor's shown position has stayed the same through 0.4 s of its samples
/// (the hand's clock), longer than a stall takes to back off (the guard's palm hold: 0.3 s),
/// and returns it; the position shown then if that takes longer than `ms`.
inline int settled(ControlWorkspace &w, int motor, int ms = 10000)
{
    constexpr double kStill = 0.4;
    const double from = newestSampleTime(w, motor);
    waitFor([&] {
        const QList<QPointF> trace = w.plotData(motor);
        return !trace.isEmpty() && trace.last().x() >= from + kStill && heldStill(trace, kStill);
    }, ms);
    return shownPosition(w, motor);
}

/// A register of a servo on the workspace's bus, read or written there (blocking, for tests).
/// It goes on the bus after every request of a higher or the same priority already waiting.
inline std::optional<int> busRegister(ControlWorkspace &w, int id, const char *name, std::optional<int> write = std::nullopt)
{
    auto value = std::make_shared<std::optional<int>>();
    const sts::Register *reg = sts::findRegister(QString::fromLatin1(name));
    EXPECT_TRUE(reg) << name;
    EXPECT_TRUE(w.handConnection()->call(BusPriority::Wizard, [=](BusSession &worker) {
        (void)worker.transact([&](BusController &bus) -> Status {
            if (write)
                if (Status s = bus.writeRegister(id, *reg, *write); !s)
                    return s;
            auto v = bus.readRegister(id, *reg);
            if (v)
                *value = *v;
            return Ok{};
        });
    }, 10));
    return *value;
}

/// Waits until servo `id` reports its torque on: the panel's torque request has been carried out
/// (it goes on the bus first, BusPriority::Safety, and the read after it).
inline bool waitForTorqueOn(ControlWorkspace &w, int id)
{
    return waitFor([&] { return busRegister(w, id, "torque_enable") == 1; }, 10000);
}

} // namespace dextra
