// SPDX-License-Identifier: GPL-3.0-or-later
// For widget tests that drive a workspace against the real-time simulated hand.
#pragma once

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
