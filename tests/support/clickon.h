// SPDX-License-Identifier: GPL-3.0-or-later
// For widget tests: find a child by object name and click it as a user would.
#pragma once

#include <QCheckBox>
#include <QTabBar>
#include <QTabWidget>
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

/// Brings `page` to the front of the tab widget that holds it with a click on its tab, as a user
/// does (fails the test when it is on no tab widget or stays behind).
inline void clickTab(QWidget *page)
{
    ASSERT_TRUE(page);
    // A tab widget keeps its pages in a stack of its own.
    QWidget *stack = page->parentWidget();
    auto *tabs = stack ? qobject_cast<QTabWidget *>(stack->parentWidget()) : nullptr;
    ASSERT_TRUE(tabs) << page->objectName().toStdString() << " is not a tab's page";
    QTabBar *bar = tabs->tabBar();
    QTest::mouseClick(bar, Qt::LeftButton, {}, bar->tabRect(tabs->indexOf(page)).center());
    ASSERT_EQ(tabs->currentWidget(), page);
}
