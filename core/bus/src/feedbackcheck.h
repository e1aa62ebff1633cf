// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QString>

#include <map>
#include <optional>

namespace dextra {

/**
 * Content checks on a servo's feedback registers (56…70), the last line of defence against a
 * frame whose 8-bit checksum passed by accident (two corrupted bytes pass 1 in 255 times).
 *
 * - Range, always: a value the ST3025 cannot report (position > 4095, |speed| above three
 *   times its top speed, |load| > 1000, voltage > 18 V, temperature > 150 °C, current > 13 A)
 *   is never a sample. These bounds are outside anything a working servo reports, so a
 *   clean-bus sample is never rejected.
 * - Agreement, only while the bus is noisy (the controller says so): a frame is accepted
 *   only when it agrees with the previous frame received from the same servo: identical
 *   fields, or changes the servo can physically make in the time between them (position
 *   at 1.5 × top speed, speed at twice the acceleration limit, load, current, voltage and
 *   temperature by bounded steps; the status, moving and async bytes unchanged). A frame
 *   with no predecessor is not
 *   accepted. One wrong frame so costs two samples, never a wrong one.
 */
class FeedbackCheck
{
public:
    /// Why `data` read at `address` cannot be a servo's report, or nullopt.
    static std::optional<QString> outOfRange(int address, const QByteArray &data);

    /// Agreement with the previous frame of `id` (see the class comment), then remembers this
    /// one, received at time `t` (s), whatever the verdict.
    bool agreesWithPrevious(int id, int address, const QByteArray &data, double t);
    void forget() { m_previous.clear(); }

private:
    struct Frame
    {
        int address = 0;
        QByteArray data;
        double time = 0;
    };
    std::map<int, Frame> m_previous;
};

} // namespace dextra
