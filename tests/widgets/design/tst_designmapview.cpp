// SPDX-License-Identifier: GPL-3.0-or-later
// The design-space map and the tolerance band in the Design workspace, driven
// by real mouse and key events on the offscreen window.
#include "design/analysisplots.h"
#include "design/designmapview.h"
#include "design/designmodel.h"
#include "design/designworkspace.h"
#include "design/parameterpanel.h"
#include "design/tolerancepanel.h"
#include "common/plotwidget.h"
#include "shell/mainwindow.h"

#include "clickon.h"
#include "waitfor.h"

#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTabBar>
#include <QTest>
#include <QUndoStack>

#include <gtest/gtest.h>

using namespace dextra;

namespace {

constexpr int kGenerous = 60000; // ms: a loaded 2-core machine shared with the whole team

/// Clicks the tab of a tabified dock, as a user brings it to the front.
void clickDockTab(QMainWindow *window, const QString &title)
{
    for (QTabBar *bar : window->findChildren<QTabBar *>()) {
        for (int i = 0; i < bar->count(); ++i) {
            if (bar->tabText(i) == title) {
                QTest::mouseClick(bar, Qt::LeftButton, {}, bar->tabRect(i).center());
                return;
            }
        }
    }
    FAIL() << "no tab " << title.toStdString();
}

void typeInto(QAbstractSpinBox *spin, const QString &text)
{
    spin->setFocus();
    spin->selectAll();
    QTest::keyClicks(spin, text);
    QTest::keyClick(spin, Qt::Key_Return);
}

} // namespace

class DesignMapViewTest : public ::testing::Test
{
protected:
    void SetUp() override
    {
        window = std::make_unique<MainWindow>();
        window->design()->newDocument();
        window->resize(1400, 900);
        window->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
        model = window->design()->model();
        view = window->design()->designMap();
        tolerance = window->design()->tolerancePanel();
    }

    void TearDown() override
    {
        window->design()->setSaveQuestion([](const QString &) { return QMessageBox::Discard; });
        window.reset();
    }

    /// Brings the map to the front at `size` cells per axis and waits for it to be complete.
    void showMap(int size)
    {
        clickDockTab(window.get(), QStringLiteral("Design map"));
        ASSERT_TRUE(waitFor([&] { return view->isActive(); }));
        typeInto(child<QSpinBox>(view, "mapSize"), QString::number(size));
        ASSERT_TRUE(waitFor([&] { return view->map() && view->map()->complete() && !view->isComputing()
                                         && view->map()->spec.x.size == size; }, kGenerous));
    }

    std::unique_ptr<MainWindow> window;
    DesignModel *model = nullptr;
    DesignMapView *view = nullptr;
    TolerancePanel *tolerance = nullptr;
};

TEST_F(DesignMapViewTest, ACoveredMapComputesNothingUntilItsTabIsClicked)
{
    // Which tab a restored layout puts in front is Qt's business; the user brings the plots
    // to the front, and from then on the map behind them must not compute on edits.
    clickDockTab(window.get(), QStringLiteral("Plots"));
    ASSERT_TRUE(waitFor([&] { return !view->isActive(); }));
    const int runs = view->runsStarted();
    typeInto(window->design()->parameterPanel()->spinBox(ParameterPanel::RB), QStringLiteral("9"));
    QApplication::processEvents();
    EXPECT_EQ(view->runsStarted(), runs);
    showMap(16);
    EXPECT_GT(view->runsStarted(), runs);
    EXPECT_DOUBLE_EQ(view->map()->basis.geometry.rB, 0.009); // the edit made while it was covered
    const DesignMap &m = *view->map();
    EXPECT_EQ(m.spec.x.variable, DesignVariable::RA);
    EXPECT_EQ(m.spec.y.variable, DesignVariable::H);
    EXPECT_EQ(m.spec.result, MapResult::StrokeTime);
    // Around the design, which it marks: R_A 56.3–168.9 mm.
    EXPECT_NEAR(m.spec.x.lower, 0.0563, 1e-12);
    EXPECT_NEAR(m.spec.x.upper, 0.1689, 1e-12);
    int valued = 0;
    for (CellState s : m.states)
        valued += s == CellState::Feasible;
    EXPECT_GT(valued, 16 * 16 / 3);
    EXPECT_TRUE(child<QLabel>(view, "mapStatus")->text().contains(QStringLiteral("click one")));
}

TEST_F(DesignMapViewTest, ClickingACellMovesTheDesignThereAsOneUndoableStep)
{
    showMap(16);
    const Geometry before = model->design().geometry;
    const int runs = view->runsStarted();
    const int steps = model->undoStack()->count();
    const DesignMapSpec spec = view->map()->spec;

    QTest::mouseClick(view->heatMap(), Qt::LeftButton, {}, view->cellCentre(3, 12));
    EXPECT_DOUBLE_EQ(model->design().geometry.rA, spec.x.valueAt(3));
    EXPECT_DOUBLE_EQ(model->design().geometry.h, spec.y.valueAt(12));
    EXPECT_DOUBLE_EQ(model->design().geometry.rB, before.rB);
    EXPECT_EQ(model->undoStack()->count(), steps + 1);
    // Moving along the map's own axes leaves the map as it is: nothing recomputed.
    QApplication::processEvents();
    EXPECT_EQ(view->runsStarted(), runs);
    EXPECT_TRUE(view->map()->complete());

    model->undoStack()->undo();
    EXPECT_EQ(model->design().geometry, before);
    EXPECT_EQ(view->runsStarted(), runs);
    // A click outside the cells (on the colour scale) changes nothing.
    QTest::mouseClick(view->heatMap(), Qt::LeftButton, {}, QPoint(view->heatMap()->width() - 5, 20));
    EXPECT_EQ(model->design().geometry, before);
}

TEST_F(DesignMapViewTest, ChangingAnotherParameterRecomputesCoarseToFine)
{
    showMap(24);
    const int runs = view->runsStarted();
    std::vector<int> strides;
    QObject::connect(view, &DesignMapView::mapUpdated, view, [&] { strides.push_back(view->map()->stride); });
    typeInto(window->design()->parameterPanel()->spinBox(ParameterPanel::RB), QStringLiteral("10"));
    ASSERT_DOUBLE_EQ(model->design().geometry.rB, 0.010);
    ASSERT_TRUE(waitFor([&] { return view->map()->complete() && view->map()->basis.geometry.rB == 0.010; }, kGenerous));
    EXPECT_GT(view->runsStarted(), runs);
    ASSERT_FALSE(strides.empty());
    EXPECT_EQ(strides.front(), 8); // a first picture from every 8th cell
    EXPECT_EQ(strides.back(), 1);
}

TEST_F(DesignMapViewTest, ResultAndAxesComeFromTheComboBoxes)
{
    showMap(12);
    auto *result = child<QComboBox>(view, "mapResult");
    auto *y = child<QComboBox>(view, "mapYVariable");
    result->setFocus();
    QTest::keyClick(result, Qt::Key_Down); // stroke time → force margin
    y->setFocus();
    QTest::keyClick(y, Qt::Key_Down); // H → L
    ASSERT_TRUE(waitFor([&] { return view->map() && view->map()->complete() && !view->isComputing()
                                     && view->map()->spec.result == MapResult::ForceMargin
                                     && view->map()->spec.y.variable == DesignVariable::L; }, kGenerous));
    EXPECT_NEAR(view->map()->spec.y.lower, 0.0069 - 0.03, 1e-12);
}

TEST_F(DesignMapViewTest, CancelStopsALargeMap)
{
    showMap(8);
    typeInto(child<QSpinBox>(view, "mapSize"), QStringLiteral("400"));
    ASSERT_TRUE(waitFor([&] { return view->isComputing(); }));
    click(child<QPushButton>(view, "mapCancel"));
    ASSERT_TRUE(waitFor([&] { return !view->isComputing(); }, kGenerous));
    EXPECT_FALSE(view->map() && view->map()->complete() && view->map()->spec.x.size == 400);
    EXPECT_TRUE(child<QLabel>(view, "mapStatus")->text().contains(QStringLiteral("Cancelled")))
        << child<QLabel>(view, "mapStatus")->text().toStdString();
}

TEST_F(DesignMapViewTest, ToleranceBandShadesTheCosPhiPlotUntilTheDesignChanges)
{
    clickDockTab(window.get(), QStringLiteral("Tolerances"));
    ASSERT_TRUE(waitFor([&] { return tolerance->isVisible(); }));
    typeInto(child<QSpinBox>(tolerance, "toleranceSamples"), QStringLiteral("2000"));
    click(child<QPushButton>(tolerance, "toleranceRun"));
    ASSERT_TRUE(waitFor([&] { return tolerance->band().has_value(); }, kGenerous));
    const ToleranceBand &band = *tolerance->band();
    EXPECT_EQ(band.completed, 2000);
    EXPECT_DOUBLE_EQ(band.spec.tolerance, 0.0002);
    EXPECT_DOUBLE_EQ(band.feasibleProbability, 1.0);
    EXPECT_TRUE(child<QLabel>(tolerance, "toleranceResult")->text().contains(QStringLiteral("Still feasible")));

    PlotWidget *family = window->design()->plots()->familyPlot();
    const int quantiles = window->design()->plots()->toleranceQuantileBand();
    const QList<QPointF> lower = family->bandLower(quantiles);
    ASSERT_EQ(lower.size(), 16);
    EXPECT_NEAR(lower.front().y(), band.band.q05.front(), 1e-12);
    EXPECT_NEAR(family->bandUpper(quantiles).back().y(), band.band.q95.back(), 1e-12);

    // The same seed again: the same band.
    const std::vector<double> first = band.band.q95;
    click(child<QPushButton>(tolerance, "toleranceRun"));
    ASSERT_TRUE(waitFor([&] { return !tolerance->isRunning(); }, kGenerous));
    ASSERT_TRUE(tolerance->band());
    EXPECT_EQ(tolerance->band()->band.q95, first);

    typeInto(window->design()->parameterPanel()->spinBox(ParameterPanel::RB), QStringLiteral("9"));
    EXPECT_FALSE(tolerance->band().has_value());
    EXPECT_TRUE(family->bandLower(quantiles).isEmpty());
}

TEST_F(DesignMapViewTest, ToleranceCancelStopsTheRun)
{
    clickDockTab(window.get(), QStringLiteral("Tolerances"));
    ASSERT_TRUE(waitFor([&] { return tolerance->isVisible(); }));
    typeInto(child<QSpinBox>(tolerance, "toleranceSamples"), QStringLiteral("1000000"));
    click(child<QPushButton>(tolerance, "toleranceRun"));
    ASSERT_TRUE(tolerance->isRunning());
    click(child<QPushButton>(tolerance, "toleranceCancel"));
    ASSERT_TRUE(waitFor([&] { return !tolerance->isRunning(); }, kGenerous));
    EXPECT_FALSE(tolerance->band().has_value());
    EXPECT_TRUE(child<QLabel>(tolerance, "toleranceResult")->text().contains(QStringLiteral("Cancelled")))
        << child<QLabel>(tolerance, "toleranceResult")->text().toStdString();
}
