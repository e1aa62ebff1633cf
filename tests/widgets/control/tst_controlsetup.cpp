// SPDX-License-Identifier: GPL-3.0-or-later
// Setting the servos up: the Control table (EEPROM written and read back, a baud change, an offset
// that carries the calibration), the Calibration tab, and the Backup tab's backup and restore.
#include "control/backuppanel.h"
#include "control/calibrationpanel.h"
#include "control/controltablepanel.h"
#include "control/controlworkspace.h"
#include "control/servopanel.h"

#include "clickon.h"
#include "connecttosim.h"
#include "waitfor.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <gtest/gtest.h>

#include <cmath>

using namespace dextra;

TEST(ControlWorkspace, ControlTableReadsAndWritesEepromWithReadBack)
{
    ControlWorkspace w;
    w.show();
    QSignalSpy messages(&w, &ControlWorkspace::statusMessage);
    ASSERT_TRUE(connectToSim(w));
    ASSERT_TRUE(waitFor([&] { return shownPosition(w, 0) > 0; }));
    ControlTablePanel *panel = w.controlTablePanel();
    QTableWidget *table = panel->table();
    const auto valueOf = [table](const char *name) -> QTableWidgetItem * {
        for (int row = 0; row < table->rowCount(); ++row)
            if (table->item(row, 1)->text() == QLatin1String(name))
                return table->item(row, 5);
        return nullptr;
    };
    panel->findChild<QPushButton *>()->click(); // "Read all"
    // Reads come back in address order: wait for the last one.
    ASSERT_TRUE(waitFor([&] { return valueOf("present_current")->text() != QStringLiteral("—"); }));
    EXPECT_EQ(valueOf("model_high")->text(), QStringLiteral("25"));
    EXPECT_EQ(valueOf("firmware_minor")->text(), QStringLiteral("20"));
    EXPECT_EQ(valueOf("lock")->text(), QStringLiteral("1"));
    // Edit an EEPROM register: written unlocked, locked again, and read back.
    valueOf("return_delay")->setText(QStringLiteral("4"));
    ASSERT_TRUE(waitFor([&] { return valueOf("return_delay")->text() == QLatin1String("4"); }));
    // An out-of-range value is refused with the register's range.
    valueOf("max_angle_limit")->setText(QStringLiteral("9000"));
    ASSERT_TRUE(waitFor([&] {
        for (const auto &m : messages)
            if (m.at(0).toString().contains(QStringLiteral("max_angle_limit (11): 9000 outside 1…4095")))
                return true;
        return false;
    }));
    EXPECT_FALSE(valueOf("present_position")->flags() & Qt::ItemIsEditable);
}

TEST(ControlWorkspace, ABaudChangeInTheControlTableTakesTheLinkAlong)
{
    struct ForgetBaud { ~ForgetBaud() { QSettings().remove(QStringLiteral("control/baud")); } } forget;
    ControlWorkspace w;
    w.show();
    QSignalSpy messages(&w, &ControlWorkspace::statusMessage);
    ASSERT_TRUE(connectToSim(w));
    ASSERT_TRUE(waitFor([&] { return shownPosition(w, 0) > 0; }));
    QTableWidget *table = w.controlTablePanel()->table();
    QTableWidgetItem *baudItem = nullptr;
    for (int row = 0; row < table->rowCount(); ++row)
        if (table->item(row, 1)->text() == QLatin1String("baud_rate"))
            baudItem = table->item(row, 5);
    ASSERT_TRUE(baudItem);
    baudItem->setText(QStringLiteral("4")); // servo 1 (the table's servo) to 115200
    auto *baud = w.findChild<QComboBox *>(QStringLiteral("baud"));
    ASSERT_TRUE(waitFor([&] { return baud->currentData().toInt() == 115200; }));
    ASSERT_TRUE(waitFor([&] {
        for (const auto &m : messages)
            if (m.at(0).toString().contains(QStringLiteral("Servo 1 now talks at 115200 baud")))
                return true;
        return false;
    }));
    EXPECT_TRUE(waitFor([&] { return baudItem->text() == QLatin1String("4"); })); // read back at the new rate
}

TEST(ControlWorkspace, AnOffsetEditInTheControlTableCarriesTheCalibrationAndModeChangesAreRefused)
{
    ControlWorkspace w;
    w.show();
    QList<MotorCalibration> limits{MotorCalibration::defaultFor(0), MotorCalibration::defaultFor(1)};
    limits[0].minStep = 1800;
    limits[0].maxStep = 2900;
    limits[1].minStep = 1200;
    limits[1].maxStep = 2300;
    w.setCalibrations(limits);
    QSignalSpy messages(&w, &ControlWorkspace::statusMessage);
    QSignalSpy carried(&w, &ControlWorkspace::calibrationsChanged);
    ASSERT_TRUE(connectToSim(w));
    ASSERT_TRUE(waitFor([&] { return shownPosition(w, 0) > 0; }));
    QTableWidget *table = w.controlTablePanel()->table();
    for (QWidget *p = w.controlTablePanel(); p; p = p->parentWidget())
        if (auto *tabs = qobject_cast<QTabWidget *>(p))
            tabs->setCurrentWidget(w.controlTablePanel());
    QApplication::setActiveWindow(&w);
    const auto edit = [table](const char *name, const QString &value) {
        for (int row = 0; row < table->rowCount(); ++row) {
            if (table->item(row, 1)->text() != QLatin1String(name))
                continue;
            QTableWidgetItem *item = table->item(row, 5);
            table->scrollToItem(item);
            const QPoint at = table->visualItemRect(item).center();
            QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, at);
            QTest::mouseDClick(table->viewport(), Qt::LeftButton, {}, at);
            QWidget *editor = QApplication::focusWidget();
            ASSERT_TRUE(editor && editor != table && editor != table->viewport()) << "no cell editor for " << name;
            QTest::keyClick(editor, Qt::Key_A, Qt::ControlModifier);
            QTest::keyClicks(editor, value);
            QTest::keyClick(editor, Qt::Key_Return);
            return;
        }
        FAIL() << name;
    };
    const auto said = [&](const QString &text) {
        return waitFor([&] {
            for (const auto &m : messages)
                if (m.at(0).toString().contains(text))
                    return true;
            return false;
        });
    };
    // The audit's repro: offset −1500 would put the limits 1800…2900 off the encoder: refused.
    edit("position_offset", QStringLiteral("-1500"));
    EXPECT_TRUE(said(QStringLiteral("would move its soft limits to 3300…4400")));
    // −300 fits: the limits move with the offset, and the design file hears of it.
    edit("position_offset", QStringLiteral("-300"));
    ASSERT_TRUE(waitFor([&] { return !carried.isEmpty(); }));
    const auto now = carried.last().at(0).value<QList<MotorCalibration>>();
    ASSERT_EQ(now.size(), 2);
    EXPECT_EQ(now[0].minStep, 2100);
    EXPECT_EQ(now[0].maxStep, 3200);
    EXPECT_EQ(now[1], limits[1]);
    EXPECT_TRUE(said(QStringLiteral("its calibration moved with it: soft limits 2100…3200")));
    // Wheel mode would make the limits meaningless.
    edit("operating_mode", QStringLiteral("1"));
    EXPECT_TRUE(said(QStringLiteral("operating_mode (33) = 1 for servo 1 refused")));
}

TEST(ControlWorkspace, CalibrationTabBuildsCalibrationsAndAppliesTheDesign)
{
    ControlWorkspace w;
    w.show();
    QSignalSpy calibrated(&w, &ControlWorkspace::calibrationsChanged);
    QSignalSpy messages(&w, &ControlWorkspace::statusMessage);
    ASSERT_TRUE(connectToSim(w));
    const int ext = firmwarePositions(0).extension;
    ASSERT_TRUE(waitFor([&] { return shownPosition(w, 0) == ext; }));
    CalibrationPanel *cal = w.calibrationPanel();
    cal->findChild<QPushButton *>(QStringLiteral("recordExtension1"))->click();
    ServoPanel *p = w.servoPanel(0);
    p->findChild<QCheckBox *>(QStringLiteral("torque"))->click();
    p->jog(150);
    ASSERT_TRUE(waitFor([&] { return std::abs(shownPosition(w, 0) - (ext + 150)) <= 1; }));
    EXPECT_NEAR(settled(w, 0), ext + 150, 1); // recorded where it stays
    cal->findChild<QPushButton *>(QStringLiteral("recordFlexion1"))->click();
    cal->findChild<QPushButton *>(QStringLiteral("build1"))->click();
    ASSERT_EQ(calibrated.size(), 1);
    const auto c = calibrated.at(0).at(0).value<QList<MotorCalibration>>();
    EXPECT_EQ(c[0].direction, 1);
    EXPECT_EQ(c[0].stepRef, ext);
    EXPECT_NEAR(c[0].minStep, ext - 20, 1);
    EXPECT_NEAR(c[0].maxStep, ext + 170, 1);
    // The new limits hold at once: a jog past them is refused.
    p->jog(400);
    ASSERT_TRUE(waitFor([&] {
        for (const auto &m : messages)
            if (m.at(0).toString().contains(QStringLiteral("soft limits")))
                return true;
        return false;
    }));
    // Apply design: a stroke that fits motor 1's recorded travel (motor 2 keeps its default).
    Stroke s;
    s.feasible = true;
    s.thetaA0 = c[0].thetaRef + 10 * kRadPerStep;
    s.deltaThetaA = 40 * kRadPerStep; // + the default 0.15 rad over-flex (98 steps) stays inside
    w.setDesignStroke(s);
    cal->findChild<QPushButton *>(QStringLiteral("applyDesign"))->click();
    ASSERT_TRUE(waitFor([&] { return std::abs(shownPosition(w, 0) - (ext + 10)) <= 1; })) << shownPosition(w, 0);
    EXPECT_EQ(p->flexionStep(), c[0].thetaToStep(s.thetaA0 + s.deltaThetaA + 0.15));
}

namespace {

/// Clicks a button of the modal dialog named `dialogName` as soon as it is open.
void answerDialogLater(const char *dialogName, QMessageBox::StandardButton answer)
{
    QTimer::singleShot(0, [name = QString::fromLatin1(dialogName), answer] {
        auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget());
        ASSERT_TRUE(box);
        ASSERT_EQ(box->objectName(), name);
        QTest::mouseClick(box->button(answer), Qt::LeftButton);
    });
}

} // namespace

TEST(ControlWorkspace, TheBackupTabBacksUpComparesWithTheServosAndRestoresTheTickedRows)
{
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("servos.backup.json"));
    ControlWorkspace w;
    w.resize(1200, 800);
    w.show();
    ASSERT_TRUE(connectToSim(w));
    BackupPanel *panel = w.backupPanel();
    ASSERT_TRUE(panel);
    w.findChild<QTabWidget *>()->setCurrentWidget(panel);
    panel->setPathProviders([file] { return file; }, [file] { return file; });
    auto *result = child<QLabel>(panel, "backupResult");
    QTableWidget *table = panel->table();

    click(child(panel, "backUp"));
    ASSERT_TRUE(waitFor([&] { return result->text().startsWith(QStringLiteral("Backed up servos 1, 2")); }, 10000))
        << result->text().toStdString();
    ASSERT_TRUE(QFile::exists(file));
    ASSERT_TRUE(panel->backup());

    // Two registers change on the servos; the comparison lists both, ticked.
    ASSERT_EQ(busRegister(w, 1, "max_temperature", 60), 60);
    ASSERT_EQ(busRegister(w, 2, "return_delay", 9), 9);
    click(child(panel, "compareLive"));
    ASSERT_TRUE(waitFor([&] { return table->rowCount() == 2; }, 10000)) << result->text().toStdString();
    EXPECT_EQ(table->item(0, BackupPanel::ColRegister)->text(), QStringLiteral("max_temperature"));
    EXPECT_EQ(table->item(0, BackupPanel::ColBackup)->text(), QStringLiteral("70"));
    EXPECT_EQ(table->item(0, BackupPanel::ColOther)->text(), QStringLiteral("60"));
    EXPECT_EQ(table->item(1, BackupPanel::ColServo)->text(), QStringLiteral("2"));
    EXPECT_EQ(table->item(0, BackupPanel::ColServo)->checkState(), Qt::Checked);

    // Untick servo 2's row with the keyboard, then restore: a Cancel writes nothing, Yes the ticked row.
    const QRect second = table->visualItemRect(table->item(1, BackupPanel::ColServo));
    QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, second.center() + QPoint(second.width() / 4, 0));
    QTest::keyClick(table, Qt::Key_Space);
    ASSERT_EQ(table->item(1, BackupPanel::ColServo)->checkState(), Qt::Unchecked);
    answerDialogLater("restoreConfirm", QMessageBox::Cancel);
    click(child(panel, "restoreSelected"));
    // Read after anything the panel submitted (a restore goes at the same priority, in order).
    EXPECT_EQ(busRegister(w, 1, "max_temperature"), 60);
    answerDialogLater("restoreConfirm", QMessageBox::Yes);
    click(child(panel, "restoreSelected"));
    ASSERT_TRUE(waitFor([&] { return result->text().startsWith(QStringLiteral("Registers restored: 1 ")); }, 10000))
        << result->text().toStdString();
    EXPECT_TRUE(result->text().contains(QStringLiteral("max_temperature 60→70 (servo 1)"))) << result->text().toStdString();
    EXPECT_TRUE(result->text().contains(QStringLiteral("EEPROM locked")));
    auto *progress = child<QProgressBar>(panel, "restoreProgress");
    EXPECT_EQ(progress->value(), progress->maximum());
    // The comparison after it: only the unticked row is left.
    ASSERT_TRUE(waitFor([&] { return table->rowCount() == 1; }, 10000));
    EXPECT_EQ(table->item(0, BackupPanel::ColRegister)->text(), QStringLiteral("return_delay"));
    EXPECT_EQ(busRegister(w, 1, "max_temperature"), 70);
    EXPECT_EQ(busRegister(w, 2, "return_delay"), 9);
    EXPECT_EQ(busRegister(w, 1, "lock"), 1);

    // A damaged file is refused with its field, and the loaded backup stays.
    QFile damaged(dir.filePath(QStringLiteral("damaged.json")));
    ASSERT_TRUE(damaged.open(QIODevice::WriteOnly));
    damaged.write(R"({"format":"dextra-servo-backup","version":3})");
    damaged.close();
    panel->setPathProviders([file] { return file; }, [&damaged] { return damaged.fileName(); });
    click(child(panel, "compareFile"));
    EXPECT_TRUE(result->text().contains(QStringLiteral("version: 3"))) << result->text().toStdString();
    EXPECT_EQ(table->rowCount(), 1);
}
