// SPDX-License-Identifier: GPL-3.0-or-later
// For widget tests that drive a workspace against the real-time simulated hand.
#pragma once

#include <QSignalSpy>
#include <QTest>

/// Processes events until `done` holds or `ms` of 10 ms waits have passed.
template<typename F>
bool waitFor(F done, int ms = 3000)
{
    for (int waited = 0; waited < ms; waited += 10) {
        if (done())
            return true;
        QTest::qWait(10);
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
