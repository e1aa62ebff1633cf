// SPDX-License-Identifier: GPL-3.0-or-later
// For widget tests that drive a workspace against the real-time simulated hand.
#pragma once

#include <QSignalSpy>
#include <QTest>

/// Processes events until `done` holds or `ms` of `stepMs` waits have passed. `done` is asked
/// after every wait, so one that polls something itself (a throw's arrival, as the session's
/// 1 ms timer does) can ask for a shorter step.
template<typename F>
bool waitFor(F done, int ms = 3000, int stepMs = 10)
{
    for (int waited = 0; waited < ms; waited += stepMs) {
        if (done())
            return true;
        QTest::qWait(stepMs);
    }
    return done();
}

/// Processes events until `spy` holds `count` signals or `ms` of 10 ms waits have passed.
/// A spy records a signal from another thread (the bus thread) the moment it is emitted, so one
/// that came before the wait began is already counted: QSignalSpy::wait() would wait for the
/// next one and time out.
inline bool waitForSignals(QSignalSpy &spy, qsizetype count = 1, int ms = 30000)
{
    return waitFor([&] { return spy.count() >= count; }, ms);
}
