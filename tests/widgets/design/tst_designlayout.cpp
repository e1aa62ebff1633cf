// SPDX-License-Identifier: GPL-3.0-or-later
// The Design window's layout: read-outs that change on every move lay nothing out again and
// repaint only what changed; the docks follow the workspace tab and are kept across a restart.
#include "design/designcanvas.h"
#include "design/designmodel.h"
#include "design/parameterpanel.h"
#include "designworkspacefixture.h"

#include <QDockWidget>
#include <QGraphicsPathItem>
#include <QHash>
#include <QLabel>
#include <QSet>
#include <QStatusBar>
#include <QTabWidget>

#include <gtest/gtest.h>

#include <cmath>

using namespace dextra;

namespace {

/// Counts the events of some types each watched widget receives.
class EventCounter : public QObject
{
public:
    explicit EventCounter(QSet<QEvent::Type> types)
        : m_types(std::move(types))
    {
    }
    QHash<QObject *, int> counts;
    bool eventFilter(QObject *o, QEvent *e) override
    {
        if (m_types.contains(e->type()))
            ++counts[o];
        return false;
    }

private:
    QSet<QEvent::Type> m_types;
};

} // namespace

TEST_F(DesignWorkspaceTest, DraggingLaysOutNothingAndRepaintsOnlyWhatChanged)
{
    // The read-outs change on every move: their text must not lay out the status bar, the docks
    // or the main window again, and boxes whose value stays must not repaint.
    QWidget *vp = canvas->viewport();
    const QPoint from = canvas->handleViewPos(DesignCanvas::Handle::PulleyCentre);
    QTest::mousePress(vp, Qt::LeftButton, {}, from);
    moveWith(vp, from + QPoint(3, 0), {});
    QApplication::processEvents();

    EventCounter layouts({QEvent::LayoutRequest});
    EventCounter paints({QEvent::Paint});
    auto *dock = window->findChild<QDockWidget *>(QStringLiteral("previewDock"));
    ASSERT_NE(dock, nullptr);
    QWidget *watchedLayouts[] = {window.get(), window->statusBar(), dock, window->design()->parameterPanel()};
    for (QWidget *w : watchedLayouts)
        w->installEventFilter(&layouts);
    QDoubleSpinBox *unchanged = spin(ParameterPanel::RA);
    unchanged->installEventFilter(&paints);
    vp->installEventFilter(&paints);
    const QString before = window->design()->pointerLabel()->text();
    for (int i = 1; i <= 10; ++i) {
        moveWith(vp, from + QPoint(3 + 2 * i, i), {});
        QApplication::processEvents();
        QApplication::processEvents();
    }
    QTest::mouseRelease(vp, Qt::LeftButton, {}, from + QPoint(23, 10));

    EXPECT_NE(window->design()->pointerLabel()->text(), before) << "the read-outs did change";
    EXPECT_GE(paints.counts.value(vp), 10) << "the canvas repainted on every move";
    for (QWidget *w : watchedLayouts)
        EXPECT_EQ(layouts.counts.value(w), 0) << w->metaObject()->className() << " laid out again";
    EXPECT_EQ(paints.counts.value(unchanged), 0) << "R_A did not change, its box must not repaint";
}

TEST_F(DesignWorkspaceTest, DraggingAcrossTheClosedFormsLimitLaysOutNothing)
{
    // The pulley dragged to the right: θ_A0* falls below θ_min = 90° on the way (near L = 19 mm),
    // so the optimum line changes from the formula to "on a bound" mid-drag. The label keeps its
    // size and the panel is not laid out again (the last attempt grew it from 284×112 to 458×98).
    QLabel *line = window->findChild<QLabel *>(QStringLiteral("optimumLabel"));
    ASSERT_NE(line, nullptr);
    QWidget *vp = canvas->viewport();
    const QPoint from = canvas->handleViewPos(DesignCanvas::Handle::PulleyCentre);
    QTest::mousePress(vp, Qt::LeftButton, {}, from);
    moveWith(vp, from + QPoint(2, 0), {});
    QApplication::processEvents();
    ASSERT_TRUE(model->analysis().sweep.analytic.applies);

    EventCounter layouts({QEvent::LayoutRequest});
    QWidget *panel = window->design()->parameterPanel();
    for (QWidget *w : {static_cast<QWidget *>(window.get()), panel})
        w->installEventFilter(&layouts);
    const QSize size = line->size();
    const int right = int(std::lround((40.0 - 6.9) * ppm)); // to L ≈ 40 mm
    bool sawApplying = false, sawBound = false;
    constexpr int kSteps = 12;
    for (int i = 1; i <= kSteps; ++i) {
        moveWith(vp, from + QPoint(2 + right * i / kSteps, 0), {});
        QApplication::processEvents();
        QApplication::processEvents();
        const bool applies = model->analysis().sweep.analytic.applies;
        sawApplying = sawApplying || applies;
        sawBound = sawBound || !applies;
        EXPECT_EQ(canvas->optimumChordItem()->isVisible(), applies);
        EXPECT_EQ(line->size(), size) << "step " << i << ": " << line->text().toStdString();
    }
    QTest::mouseRelease(vp, Qt::LeftButton, {}, from + QPoint(2 + right, 0));
    EXPECT_GT(model->design().geometry.l, 0.03);
    EXPECT_TRUE(sawApplying);
    EXPECT_TRUE(sawBound);
    EXPECT_EQ(layouts.counts.value(panel), 0) << "the parameter panel laid out again";
    EXPECT_EQ(layouts.counts.value(window.get()), 0) << "the window laid out again";
}

TEST_F(DesignWorkspaceTest, ReadoutsGrowForLongerTextAndStaySelectable)
{
    QLabel *result = window->findChild<QLabel *>(QStringLiteral("resultLabel"));
    ASSERT_NE(result, nullptr);
    QApplication::processEvents();
    EXPECT_EQ(result->geometry(), result->parentWidget()->rect());

    // A status read-out wider than before: it grows, and does not shrink back for a short text.
    QLabel *pointer = window->design()->pointerLabel();
    pointer->setText(QStringLiteral("x 123456789.0 mm  y 123456789.0 mm  (a long read-out)"));
    QApplication::processEvents();
    QApplication::processEvents();
    EXPECT_GE(pointer->width(), pointer->sizeHint().width());
    const int wide = pointer->width();
    pointer->setText(QStringLiteral("x 1 mm"));
    QApplication::processEvents();
    EXPECT_EQ(pointer->width(), wide);

    // Selectable while the pointer is over the numbers, as before.
    EXPECT_EQ(result->textInteractionFlags(), Qt::NoTextInteraction);
    QTest::mouseMove(result, result->rect().center());
    QEvent enter(QEvent::Enter);
    QApplication::sendEvent(result, &enter);
    EXPECT_TRUE(result->textInteractionFlags().testFlag(Qt::TextSelectableByMouse));
    QEvent leave(QEvent::Leave);
    QApplication::sendEvent(result, &leave);
    EXPECT_EQ(result->textInteractionFlags(), Qt::NoTextInteraction);
}

TEST_F(DesignWorkspaceTest, AnotherWorkspaceTabHidesTheDesignDocks)
{
    // The hook the Control workspace plugs into.
    auto *control = new QLabel(QStringLiteral("control"));
    const int index = window->addWorkspace(control, QStringLiteral("Control"));
    auto *plotsDock = window->findChild<QDockWidget *>(QStringLiteral("plotsDock"));
    ASSERT_TRUE(plotsDock->isVisible());
    window->workspaces()->setCurrentIndex(index);
    EXPECT_FALSE(plotsDock->isVisible());
    window->workspaces()->setCurrentIndex(0);
    EXPECT_TRUE(plotsDock->isVisible());
}

TEST_F(DesignWorkspaceTest, ClosingOnAnotherWorkspaceKeepsTheDesignDockLayout)
{
    const int index = window->addWorkspace(new QLabel(QStringLiteral("control")), QStringLiteral("Control"));
    window->workspaces()->setCurrentIndex(index);
    ASSERT_TRUE(window->close());
    MainWindow second;
    second.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&second));
    EXPECT_TRUE(second.findChild<QDockWidget *>(QStringLiteral("plotsDock"))->isVisible());
    EXPECT_TRUE(second.findChild<QDockWidget *>(QStringLiteral("parametersDock"))->isVisible());
    second.close();
}
