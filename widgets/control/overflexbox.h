// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/design/operatingpoint.h"

#include <QCoreApplication>
#include <QDoubleSpinBox>

#include <numbers>

namespace dextra {

/// The over-flex beyond Δθ_A for "apply design", in degrees like every other angle of the
/// Control workspace; it starts at the firmware header's over-flex (kDefaultOverFlex).
inline QDoubleSpinBox *overFlexBox()
{
    constexpr double deg = 180 / std::numbers::pi;
    auto *box = new QDoubleSpinBox;
    box->setRange(0, 45);
    box->setSingleStep(0.5);
    box->setDecimals(2);
    box->setValue(kDefaultOverFlex * deg);
    box->setSuffix(QStringLiteral("°"));
    box->setToolTip(QCoreApplication::translate("dextra", "Beyond Δθ_A so the finger presses on the palm "
                                                          "(the firmware header uses %1°)")
                        .arg(kDefaultOverFlex * deg, 0, 'f', 2));
    return box;
}

/// The box's value in rad, for the core (motorPoses()).
inline double overFlexRadians(const QDoubleSpinBox *box)
{
    return box->value() / (180 / std::numbers::pi);
}

} // namespace dextra
