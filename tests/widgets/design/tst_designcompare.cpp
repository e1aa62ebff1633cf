// SPDX-License-Identifier: GPL-3.0-or-later
// The compare panel: a pinned reference against the design, value by value and as ratios, and
// both at an equal cos φ0 (Table IV), saying so when one of them cannot reach it.
#include "design/analysisplots.h"
#include "design/comparepanel.h"
#include "design/designmodel.h"
#include "design/parameterpanel.h"
#include "common/plotwidget.h"
#include "designworkspacefixture.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QTableWidget>

#include <gtest/gtest.h>

using namespace dextra;

TEST_F(DesignWorkspaceTest, CompareShowsTheReferenceAndRatios)
{
    QTest::mouseClick(window->design()->comparePanel()->pinButton(), Qt::LeftButton);
    ASSERT_TRUE(model->hasReference());
    QDoubleSpinBox *ra = spin(ParameterPanel::RA);
    ra->selectAll();
    QTest::keyClicks(ra, QStringLiteral("58.6"));
    QTest::keyClick(ra, Qt::Key_Return);
    QTableWidget *table = window->design()->comparePanel()->table();
    EXPECT_EQ(table->item(0, 0)->text(), units::mm(0.1126, 2));
    EXPECT_EQ(table->item(0, 1)->text(), units::mm(0.0586, 2));
    EXPECT_EQ(table->item(0, 2)->text(), units::number(0.0586 / 0.1126, 3));
    EXPECT_FALSE(containsNan(table->item(2, 2)->text()));
    EXPECT_TRUE(window->design()->plots()->familyPlot()->seriesData(AnalysisPlots::kSpread).size() > 1)
        << "the reference curve is overlaid";
}

TEST_F(DesignWorkspaceTest, CompareAtEqualCosPhi0ReproducesTableIV)
{
    // Table IV (docs/model.md §4): the built hand against R_A = 58.6 mm, both where cos φ0 = 0.96;
    // the smaller lever then needs Δθ_A = 0.5409 rad.
    QTest::mouseClick(window->design()->comparePanel()->pinButton(), Qt::LeftButton);
    QDoubleSpinBox *ra = spin(ParameterPanel::RA);
    ra->selectAll();
    QTest::keyClicks(ra, QStringLiteral("58.6"));
    QTest::keyClick(ra, Qt::Key_Return);
    window->design()->setAngleUnit(AngleUnit::Radians);
    QTest::mouseClick(window->design()->comparePanel()->matchBox(), Qt::LeftButton);
    ASSERT_TRUE(window->design()->comparePanel()->matchBox()->isChecked());

    QTableWidget *table = window->design()->comparePanel()->table();
    EXPECT_EQ(table->item(1, 1)->text(), units::number(0.96, 4));
    EXPECT_EQ(table->item(2, 1)->text(), units::angle(0.5409, AngleUnit::Radians));
    window->design()->setAngleUnit(AngleUnit::Degrees);
}

TEST_F(DesignWorkspaceTest, CompareSaysSoWhenOneDesignCannotStartAtTheCosPhi0)
{
    QTest::mouseClick(window->design()->comparePanel()->pinButton(), Qt::LeftButton);
    // A start-angle range of 1°: cos φ0 stays near its value at 90° and never falls to 0.5.
    typeInto(spin(ParameterPanel::ThetaMax), QStringLiteral("91"));
    ComparePanel *compare = window->design()->comparePanel();
    compare->matchValueBox()->setValue(0.5);
    QTest::mouseClick(compare->matchBox(), Qt::LeftButton);
    ASSERT_TRUE(compare->matchBox()->isChecked());
    QTableWidget *table = compare->table();
    EXPECT_EQ(table->item(1, 1)->text(), ComparePanel::tr("unreachable"));
    EXPECT_EQ(table->item(2, 1)->text(), ComparePanel::tr("unreachable"));
    EXPECT_EQ(table->item(1, 2)->text(), QStringLiteral("—"));
}
