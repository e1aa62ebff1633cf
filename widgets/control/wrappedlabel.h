// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QLabel>

namespace dextra {

/// A label that wraps its text: a long note or message in a tab or wizard page must not set
/// the page's minimum width (one unwrapped note once widened the Control workspace to 1429 px).
inline QLabel *wrappedLabel(const QString &text = {})
{
    auto *label = new QLabel(text);
    label->setWordWrap(true);
    return label;
}

} // namespace dextra
