// SPDX-License-Identifier: GPL-3.0-or-later
// For the Design workspace's widget tests (tst_design*.cpp): the main window on the built-in
// design, shown offscreen, with its dialogs answered by the test; real drags and typed values.
#pragma once

#include "design/designcanvas.h"
#include "design/designmodel.h"
#include "design/designworkspace.h"
#include "design/parameterpanel.h"
#include "shell/mainwindow.h"

#include <QApplication>
#include <QDoubleSpinBox>
#include <QMessageBox>
#include <QMouseEvent>
#include <QRegularExpression>
#include <QStringList>
#include <QTest>

#include <gtest/gtest.h>

#include <memory>

/// A move with buttons and modifiers held: QTest::mouseMove cannot carry modifiers.
inline void moveWith(QWidget *w, QPoint pos, Qt::KeyboardModifiers mods)
{
    QMouseEvent e(QEvent::MouseMove, QPointF(pos), QPointF(w->mapToGlobal(pos)), Qt::NoButton, Qt::LeftButton, mods);
    QApplication::sendEvent(w, &e);
}

/// Press on `from`, move there in a few steps, release on `to`: a real drag.
inline void drag(QWidget *viewport, QPoint from, QPoint to, Qt::KeyboardModifiers mods = {})
{
    QTest::mousePress(viewport, Qt::LeftButton, mods, from);
    constexpr int kSteps = 5;
    for (int i = 1; i <= kSteps; ++i)
        moveWith(viewport, from + (to - from) * i / kSteps, mods);
    QTest::mouseRelease(viewport, Qt::LeftButton, mods, to);
}

inline bool containsNan(const QString &s)
{
    // Whole words: "infeasible" is a fine word, "inf" and "nan" are not numbers.
    static const QRegularExpression bad(QStringLiteral("\\b(nan|inf|-inf)\\b"),
                                        QRegularExpression::CaseInsensitiveOption);
    return s.contains(bad);
}

/// Focus, select all, type `text` and Return, as a user edits a spin box.
inline void typeInto(QDoubleSpinBox *box, const QString &text)
{
    box->setFocus();
    box->selectAll();
    QTest::keyClicks(box, text);
    QTest::keyClick(box, Qt::Key_Return);
    QApplication::processEvents();
}

/// The main window shown offscreen on a new document (the built-in Table III design), the
/// canvas fitted to it; messages are collected and the save questions answered by the test.
class DesignWorkspaceTest : public ::testing::Test
{
protected:
    void SetUp() override
    {
        window = std::make_unique<dextra::MainWindow>();
        window->design()->setMessageSink([this](const QString &title, const QString &text) {
            messages << (title + QLatin1Char('|') + text);
        });
        window->design()->setSaveQuestion([this](const QString &) { return saveAnswer; });
        window->design()->setSavePathQuestion([this](const QString &, const QString &) { return savePath; });
        window->design()->newDocument();
        window->resize(1400, 900);
        window->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
        canvas = window->design()->canvas();
        canvas->fitToView();
        QApplication::processEvents();
        model = window->design()->model();
        ppm = canvas->pixelsPerMm();
        ASSERT_GT(ppm, 1.0) << "the mechanism should be framed at a usable scale";
    }

    void TearDown() override
    {
        window->design()->setSaveQuestion([](const QString &) { return QMessageBox::Discard; });
        window.reset();
    }

    QDoubleSpinBox *spin(dextra::ParameterPanel::Field f) const { return window->design()->parameterPanel()->spinBox(f); }
    Eigen::Vector2d designPointAt(QPoint viewPos) const
    {
        return dextra::DesignCanvas::fromScene(canvas->mapToScene(viewPos));
    }

    std::unique_ptr<dextra::MainWindow> window;
    dextra::DesignCanvas *canvas = nullptr;
    dextra::DesignModel *model = nullptr;
    double ppm = 0;
    QStringList messages;
    QMessageBox::StandardButton saveAnswer = QMessageBox::Cancel;
    QString savePath;
};
