// SPDX-License-Identifier: GPL-3.0-or-later
// Servo health in the Control workspace against the real-time simulated hand: alarms in the
// Health tab, the servo panel and the status line, acknowledged with the mouse; protection
// settings changed with the mouse and the keyboard reach the one guard in the bus thread.
#include "control/controlworkspace.h"
#include "control/healthpanel.h"
#include "control/servopanel.h"
#include "common/plotwidget.h"

#include "dextra/bus/busworker.h"
#include "dextra/bus/controltable.h"
#include "dextra/sim/simhand.h"
#include "clickon.h"
#include "connecttosim.h"
#include "waitfor.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <QScopeGuard>
#include <QTreeWidget>

#include <gtest/gtest.h>

using namespace dextra;

namespace {

/// The workspace at `size`, shown, connected to the simulated hand, and its Health tab
/// clicked open as a user opens it.
void showOnTheHealthTab(ControlWorkspace &w, QSize size)
{
    w.resize(size);
    w.show();
    ASSERT_TRUE(connectToSim(w));
    clickTab(w.healthPanel());
}

void setSimTemperature(SimControl &c, int motor, double celsius)
{
    onSimHand(c, [&](sim::SimulatedHand &hand) { hand.servo(motor).setTemperature(celsius); });
}

template<typename T>
T onBusThread(ControlWorkspace &w, std::function<T(BusSession &)> f)
{
    auto value = std::make_shared<T>();
    EXPECT_TRUE(w.handConnection()->call(BusPriority::Safety, [value, f](BusSession &s) { *value = f(s); }, 30));
    return *value;
}

QTreeWidgetItem *alarmRow(QTreeWidget *list, int id, AlarmKind kind)
{
    for (int i = 0; i < list->topLevelItemCount(); ++i) {
        QTreeWidgetItem *item = list->topLevelItem(i);
        if (item->data(0, Qt::UserRole).toInt() == id && item->data(1, Qt::UserRole).toInt() == int(kind))
            return item;
    }
    return nullptr;
}

/// Types `text` into a spin box with the keyboard (select all, the digits, Enter).
void typeInto(QDoubleSpinBox *box, const QString &text)
{
    click(box);
    QTest::keyClick(box, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(box, text);
    QTest::keyClick(box, Qt::Key_Return);
}

} // namespace

TEST(HealthPanel, AnAlarmShowsInTheListThePanelAndTheStatusAndIsAcknowledgedWithTheMouse)
{
    SimControl sim;
    ControlWorkspace &w = sim.w;
    QSignalSpy messages(&w, &ControlWorkspace::statusMessage);
    ASSERT_NO_FATAL_FAILURE(showOnTheHealthTab(w, {1100, 800}));
    HealthPanel *h = w.healthPanel();
    auto *list = child<QTreeWidget>(h, "alarmList");
    ASSERT_TRUE(list);
    ASSERT_TRUE(waitFor([&] { return !h->trends().ids().empty(); })) << "the trends fill from the samples";
    EXPECT_EQ(list->topLevelItemCount(), 0);

    setSimTemperature(sim, 1, 62); // servo ID 2: over the 60 °C alarm, under the 65 °C protection
    ASSERT_TRUE(waitFor([&] { return alarmRow(list, 2, AlarmKind::Temperature) != nullptr; }));
    EXPECT_EQ(alarmRow(list, 2, AlarmKind::Temperature)->text(2), QStringLiteral("active"));
    auto *panelAlarms = child<QLabel>(w.servoPanel(1), "alarms");
    ASSERT_TRUE(panelAlarms);
    EXPECT_TRUE(panelAlarms->isVisible());
    EXPECT_TRUE(panelAlarms->text().contains(QStringLiteral("62 °C"))) << panelAlarms->text().toStdString();
    EXPECT_TRUE(panelAlarms->styleSheet().contains(QStringLiteral("#c62828")));
    EXPECT_FALSE(child<QLabel>(w.servoPanel(0), "alarms")->isVisible()) << "motor 1 is fine";
    bool said = false;
    for (const auto &m : messages)
        said = said || m.at(0).toString().startsWith(QStringLiteral("Alarm: servo 2: temperature"));
    EXPECT_TRUE(said);

    // Select it with the mouse and acknowledge: it stays listed while it lasts.
    QTreeWidgetItem *row = alarmRow(list, 2, AlarmKind::Temperature);
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(row).center());
    click(child<QPushButton>(h, "acknowledge"));
    ASSERT_TRUE(waitFor([&] {
        QTreeWidgetItem *r = alarmRow(list, 2, AlarmKind::Temperature);
        return r && r->text(2) == QStringLiteral("acknowledged");
    }));
    EXPECT_TRUE(panelAlarms->text().contains(QStringLiteral("acknowledged")));
    // Cooler: acknowledged and over, it goes from the list and the panel.
    setSimTemperature(sim, 1, 40);
    ASSERT_TRUE(waitFor([&] { return list->topLevelItemCount() == 0; }));
    EXPECT_FALSE(panelAlarms->isVisible());
    h->refreshPlots();
    EXPECT_FALSE(h->plot(HealthQuantity::Temperature)->seriesData(1).isEmpty()) << "servo 2's temperature trend";
}

TEST(HealthPanel, ProtectionSettingsChangedWithMouseAndKeysReachTheGuardAndActOnTheSimulatedHand)
{
    SimControl sim;
    ControlWorkspace &w = sim.w;
    ASSERT_NO_FATAL_FAILURE(showOnTheHealthTab(w, {1100, 800}));
    HealthPanel *h = w.healthPanel();
    auto *enabled = child<QCheckBox>(h, "protection");
    ASSERT_TRUE(enabled && enabled->isChecked()) << "on by default";
    ASSERT_TRUE(onBusThread<bool>(w, [](BusSession &bw) { return bw.guard().protection().enabled; }));
    click(enabled);
    ASSERT_TRUE(waitFor([&] { return !onBusThread<bool>(w, [](BusSession &bw) { return bw.guard().protection().enabled; }); }));
    click(enabled);
    ASSERT_TRUE(waitFor([&] { return onBusThread<bool>(w, [](BusSession &bw) { return bw.guard().protection().enabled; }); }));

    // The temperature limit typed in: 50 °C.
    typeInto(child<QDoubleSpinBox>(h, "maxTemperature"), QStringLiteral("50"));
    ASSERT_TRUE(waitFor([&] { return onBusThread<double>(w, [](BusSession &bw) { return bw.guard().protection().maxTemperature; }) == 50; }));
    const auto torqueLimit = [&] {
        int limit = 0;
        onSimHand(sim, [&](sim::SimulatedHand &hand) { limit = hand.servo(0).regWord(sts::RegTorqueLimit); });
        return limit;
    };
    EXPECT_EQ(torqueLimit(), 1000);
    setSimTemperature(sim, 0, 55); // over the new limit: servo 1 drops to the holding torque
    ASSERT_TRUE(waitFor([&] { return torqueLimit() == 300; })) << torqueLimit();
    auto *list = child<QTreeWidget>(h, "alarmList");
    ASSERT_TRUE(waitFor([&] { return alarmRow(list, 1, AlarmKind::Protection) != nullptr; }));
    auto *panelAlarms = child<QLabel>(w.servoPanel(0), "alarms");
    EXPECT_TRUE(panelAlarms->text().contains(QStringLiteral("protection limited its torque to 30 %")))
        << panelAlarms->text().toStdString();

    // Cooled down, the servo panel's Acknowledge re-arms it and gives the torque back.
    setSimTemperature(sim, 0, 30);
    ASSERT_TRUE(waitFor([&] { return child<QLabel>(w.servoPanel(0), "temperature")->text().contains(QStringLiteral("30")); }));
    click(child<QPushButton>(w.servoPanel(0), "acknowledgeAlarms"));
    ASSERT_TRUE(waitFor([&] { return torqueLimit() == 1000; })) << torqueLimit();
    ASSERT_TRUE(waitFor([&] { return alarmRow(list, 1, AlarmKind::Protection) == nullptr; }));
    EXPECT_FALSE(onBusThread<bool>(w, [](BusSession &bw) { return bw.guard().tripped(1); }));
}
namespace {
QStringList g_painterWarnings; ///< what Qt said about painting while a test listened
void collectPainterWarnings(QtMsgType, const QMessageLogContext &, const QString &message)
{
    if (message.startsWith(QLatin1String("QPainter")))
        g_painterWarnings << message;
}
} // namespace

TEST(HealthPanel, TheFourTrendsShowTheSameLastMinutesAndPaintWithoutAWarning)
{
    g_painterWarnings.clear();
    const QtMessageHandler previous = qInstallMessageHandler(collectPainterWarnings);
    const auto restore = qScopeGuard([previous] { qInstallMessageHandler(previous); });
    ControlWorkspace w;
    ASSERT_NO_FATAL_FAILURE(showOnTheHealthTab(w, {1400, 900}));
    HealthPanel *h = w.healthPanel();
    const HealthQuantity quantities[] = {HealthQuantity::Temperature, HealthQuantity::Voltage, HealthQuantity::Load,
                                         HealthQuantity::Current};
    // Two refreshes with samples: the first fits the ranges, the second finds them in place.
    ASSERT_TRUE(waitFor([&] { return !h->plot(HealthQuantity::Current)->seriesData(0).isEmpty(); }, 30000));
    for (int refresh = 0; refresh < 2; ++refresh) {
        h->refreshPlots();
        for (HealthQuantity q : quantities)
            h->plot(q)->repaint();
    }
    for (HealthQuantity q : quantities) {
        // The samples span a second or two; the axis spans the ten minutes the trends keep.
        const auto [lo, hi] = h->plot(q)->xRange();
        EXPECT_DOUBLE_EQ(lo, -h->trends().span() / 60.0) << int(q);
        EXPECT_DOUBLE_EQ(hi, 0.0) << int(q);
    }
    (void)w.grab();
    EXPECT_TRUE(g_painterWarnings.isEmpty()) << g_painterWarnings.size() << " warnings, the first: "
                                             << g_painterWarnings.value(0).toStdString();
}
