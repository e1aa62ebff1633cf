// SPDX-License-Identifier: GPL-3.0-or-later
// For widget tests: find a child by object name and click it as a user would.
#pragma once

#include <QCheckBox>
#include <QTest>
#include <QWidget>

#include <gtest/gtest.h>

template<typename T = QWidget>
T *child(QObject *parent, const char *name)
{
    return parent->findChild<T *>(QLatin1String(name));
}

/// A real mouse click on a visible, enabled widget (fails the test otherwise).
inline void click(QWidget *w)
{
    ASSERT_TRUE(w);
    ASSERT_TRUE(w->isVisible()) << w->objectName().toStdString();
    ASSERT_TRUE(w->isEnabled()) << w->objectName().toStdString();
    // A check box reacts on its indicator and text only, not on the rest of a wide row.
    const QPoint at = qobject_cast<QCheckBox *>(w) ? QPoint(8, w->height() / 2) : w->rect().center();
    QTest::mouseClick(w, Qt::LeftButton, {}, at);
}
