// SPDX-License-Identifier: GPL-3.0-or-later
// dextra-cli backup, restore and diff against one dextra-sim over a pty, so what one command
// writes to the servos the next one reads back.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <functional>

#include "clirun.h"
#include "simprocess.h"

namespace {

using dextra::test::CliRun;
using dextra::test::runCli;

QJsonObject readJson(const QString &path)
{
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << path.toStdString();
    return QJsonDocument::fromJson(f.readAll()).object();
}

/// A copy of a backup with servo `id`'s registers changed by `edit(name, value&)`.
QByteArray edited(const QJsonObject &backup, int id, const std::function<void(const QString &, QJsonValue &)> &edit)
{
    QJsonObject root = backup;
    QJsonArray servos = root.value(QStringLiteral("servos")).toArray();
    for (qsizetype i = 0; i < servos.size(); ++i) {
        QJsonObject s = servos[i].toObject();
        if (s.value(QStringLiteral("id")).toInt() != id)
            continue;
        QJsonArray regs = s.value(QStringLiteral("registers")).toArray();
        for (qsizetype k = 0; k < regs.size(); ++k) {
            QJsonObject r = regs[k].toObject();
            QJsonValue v = r.value(QStringLiteral("value"));
            edit(r.value(QStringLiteral("name")).toString(), v);
            r.insert(QStringLiteral("value"), v);
            regs[k] = r;
            if (r.value(QStringLiteral("name")).toString() == QLatin1String("id"))
                s.insert(QStringLiteral("id"), v);
        }
        s.insert(QStringLiteral("registers"), regs);
        servos[i] = s;
    }
    root.insert(QStringLiteral("servos"), servos);
    return QJsonDocument(root).toJson();
}

QStringList differing(const CliRun &r)
{
    QStringList names;
    for (const QJsonValue &d : r.json().value(QStringLiteral("differences")).toArray())
        names << QStringLiteral("%1:%2").arg(d[QStringLiteral("id")].toInt()).arg(d[QStringLiteral("register")].toString());
    return names;
}

void expectOneLineError(const CliRun &r, int exitCode, const QStringList &names)
{
    EXPECT_EQ(r.exitCode, exitCode) << r.err.toStdString();
    EXPECT_TRUE(r.out.isEmpty()) << r.out.toStdString();
    EXPECT_EQ(r.err.count('\n'), 1) << r.err.toStdString();
    for (const QString &n : names)
        EXPECT_TRUE(QString::fromUtf8(r.err).contains(n)) << r.err.toStdString() << " lacks " << n.toStdString();
}

} // namespace

TEST(BackupCli, BackupDiffRestoreAgainstOneSimulatedHand)
{
    SimProcess sim;
    ASSERT_FALSE(sim.path().isEmpty());
    QTemporaryDir dir;
    const QString original = dir.filePath(QStringLiteral("original.json"));
    CliRun r = runCli({QStringLiteral("backup"), QStringLiteral("--port"), sim.path(), QStringLiteral("--out"), original});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonArray servos = r.json().value(QStringLiteral("servos")).toArray();
    ASSERT_EQ(servos.size(), 2); // the scan found both
    EXPECT_EQ(servos[0][QStringLiteral("model")].toInt(), 6410);
    EXPECT_EQ(servos[1][QStringLiteral("firmware")].toString(), QStringLiteral("3.20"));
    EXPECT_EQ(readJson(original).value(QStringLiteral("format")).toString(), QStringLiteral("dextra-servo-backup"));

    // A configuration to put on the servos: restoring it changes them.
    const QString wanted = dextra::test::writeFile(dir, QStringLiteral("wanted.json"),
                                                   edited(readJson(original), 1, [](const QString &name, QJsonValue &v) {
        if (name == QLatin1String("max_temperature"))
            v = 60;
        if (name == QLatin1String("return_delay"))
            v = 5;
    }));
    r = runCli({QStringLiteral("diff"), original, wanted});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_FALSE(r.json().value(QStringLiteral("identical")).toBool());
    EXPECT_EQ(differing(r), (QStringList{QStringLiteral("1:return_delay"), QStringLiteral("1:max_temperature")}));
    EXPECT_EQ(r.json().value(QStringLiteral("differences")).toArray()[1][QStringLiteral("left")].toInt(), 70);
    EXPECT_EQ(r.json().value(QStringLiteral("differences")).toArray()[1][QStringLiteral("right")].toInt(), 60);

    r = runCli({QStringLiteral("restore"), QStringLiteral("--port"), sim.path(), wanted, QStringLiteral("--only"),
                QStringLiteral("max_temperature")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonArray written = r.json().value(QStringLiteral("written")).toArray();
    ASSERT_EQ(written.size(), 1);
    EXPECT_EQ(written[0][QStringLiteral("register")].toString(), QStringLiteral("max_temperature"));
    EXPECT_EQ(written[0][QStringLiteral("from")].toInt(), 70);
    EXPECT_EQ(written[0][QStringLiteral("to")].toInt(), 60);
    EXPECT_TRUE(r.json().value(QStringLiteral("eeprom_locked")).toObject().value(QStringLiteral("1")).toBool());

    r = runCli({QStringLiteral("diff"), wanted, QStringLiteral("--port"), sim.path()});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_EQ(differing(r), (QStringList{QStringLiteral("1:return_delay")}));

    r = runCli({QStringLiteral("restore"), QStringLiteral("--port"), sim.path(), original});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_EQ(r.json().value(QStringLiteral("written")).toArray().size(), 1); // max_temperature back to 70
    r = runCli({QStringLiteral("diff"), original, QStringLiteral("--port"), sim.path()});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.json().value(QStringLiteral("identical")).toBool()) << r.out.toStdString();

    // A renumbered servo: the backup's servo 1 restored onto the servo now at ID 7.
    const QString renumbered = dextra::test::writeFile(dir, QStringLiteral("renumbered.json"),
                                                       edited(readJson(original), 1, [](const QString &name, QJsonValue &v) {
        if (name == QLatin1String("id"))
            v = 7;
    }));
    r = runCli({QStringLiteral("restore"), QStringLiteral("--port"), sim.path(), renumbered});
    ASSERT_EQ(r.exitCode, 1);
    expectOneLineError(r, 1, {QStringLiteral("servo 7"), QStringLiteral("nothing written")});
    r = runCli({QStringLiteral("restore"), QStringLiteral("--port"), sim.path(), renumbered, QStringLiteral("--map"), QStringLiteral("7=1")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    r = runCli({QStringLiteral("diff"), renumbered, QStringLiteral("--port"), sim.path()});
    EXPECT_TRUE(r.json().value(QStringLiteral("identical")).toBool()) << r.out.toStdString();
    r = runCli({QStringLiteral("restore"), QStringLiteral("--port"), sim.path(), original, QStringLiteral("--map"), QStringLiteral("1=7")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    r = runCli({QStringLiteral("diff"), original, QStringLiteral("--port"), sim.path()});
    EXPECT_TRUE(r.json().value(QStringLiteral("identical")).toBool()) << r.out.toStdString();
}

TEST(BackupCli, BadInputIsOneLineWithTheCliExitCodes)
{
    QTemporaryDir dir;
    const QString good = dir.filePath(QStringLiteral("good.json"));
    CliRun r = runCli({QStringLiteral("backup"), QStringLiteral("--port"), QStringLiteral("sim"), QStringLiteral("--ids"),
                       QStringLiteral("1,2"), QStringLiteral("--out"), good});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    QJsonObject root = readJson(good);
    root.insert(QStringLiteral("version"), 9);
    const QString later = dextra::test::writeFile(dir, QStringLiteral("later.json"), QJsonDocument(root).toJson());
    expectOneLineError(runCli({QStringLiteral("diff"), good, later}), 1, {later, QStringLiteral("version"), QStringLiteral("9")});
    const QString cut = dextra::test::writeFile(dir, QStringLiteral("cut.json"), QJsonDocument(readJson(good)).toJson().left(300));
    expectOneLineError(runCli({QStringLiteral("restore"), QStringLiteral("--port"), QStringLiteral("sim"), cut}), 1,
                       {cut, QStringLiteral("not JSON")});
    expectOneLineError(runCli({QStringLiteral("restore"), QStringLiteral("--port"), QStringLiteral("sim"), good,
                               QStringLiteral("--only"), QStringLiteral("goal_position")}),
                       2, {QStringLiteral("goal_position (42)")});
    expectOneLineError(runCli({QStringLiteral("restore"), QStringLiteral("--port"), QStringLiteral("sim"), good,
                               QStringLiteral("--only"), QStringLiteral("max_temprature")}),
                       2, {QStringLiteral("max_temprature")});
    expectOneLineError(runCli({QStringLiteral("restore"), QStringLiteral("--port"), QStringLiteral("sim"), good,
                               QStringLiteral("--map"), QStringLiteral("1:3")}),
                       2, {QStringLiteral("--map"), QStringLiteral("1:3")});
    expectOneLineError(runCli({QStringLiteral("backup"), QStringLiteral("--port"), QStringLiteral("sim")}), 2, {QStringLiteral("--out")});
    expectOneLineError(runCli({QStringLiteral("diff"), good}), 2, {QStringLiteral("two backup files")});
    expectOneLineError(runCli({QStringLiteral("backup"), QStringLiteral("--port"), QStringLiteral("sim"), QStringLiteral("--ids"),
                               QStringLiteral("9"), QStringLiteral("--out"), dir.filePath(QStringLiteral("x.json"))}),
                       1, {QStringLiteral("servo 9")});
    EXPECT_FALSE(QFile::exists(dir.filePath(QStringLiteral("x.json"))));
    expectOneLineError(runCli({QStringLiteral("backup"), QStringLiteral("--port"), QStringLiteral("sim"), QStringLiteral("--out"),
                               dir.filePath(QStringLiteral("no/such/dir.json"))}),
                       1, {QStringLiteral("no/such/dir.json")});
}

TEST(BackupCli, AnOffsetRestoreMovesTheDesignFilesCalibrationWithIt)
{
    SimProcess sim;
    ASSERT_FALSE(sim.path().isEmpty());
    QTemporaryDir dir;
    const QString design = dir.filePath(QStringLiteral("hand.json"));
    ASSERT_TRUE(QFile::copy(QStringLiteral(DEXTRA_RESOURCES "/designs/table3.json"), design));
    const QString original = dir.filePath(QStringLiteral("original.json"));
    CliRun r = runCli({QStringLiteral("backup"), QStringLiteral("--port"), sim.path(), QStringLiteral("--ids"), QStringLiteral("1,2"),
                       QStringLiteral("--out"), original});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QString offset = dextra::test::writeFile(dir, QStringLiteral("offset.json"),
                                                   edited(readJson(original), 1, [](const QString &name, QJsonValue &v) {
        if (name == QLatin1String("position_offset"))
            v = 50;
    }));
    // Present = shaft − offset: with 50 more offset the same shaft reads 50 steps lower, so
    // motor 1's soft limits 1800…2900 move to 1750…2850 in the design file.
    r = runCli({QStringLiteral("restore"), QStringLiteral("--port"), sim.path(), offset, QStringLiteral("--design"), design});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_EQ(r.json().value(QStringLiteral("calibrations_carried")).toArray().size(), 1);
    QJsonObject motor = readJson(design).value(QStringLiteral("motors")).toArray()[0].toObject();
    EXPECT_EQ(motor.value(QStringLiteral("min_step")).toInt(), 1750);
    EXPECT_EQ(motor.value(QStringLiteral("max_step")).toInt(), 2850);
    EXPECT_EQ(motor.value(QStringLiteral("step_ref")).toInt(), 1998);
    r = runCli({QStringLiteral("restore"), QStringLiteral("--port"), sim.path(), original, QStringLiteral("--design"), design});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    motor = readJson(design).value(QStringLiteral("motors")).toArray()[0].toObject();
    EXPECT_EQ(motor.value(QStringLiteral("min_step")).toInt(), 1800);
    EXPECT_EQ(motor.value(QStringLiteral("max_step")).toInt(), 2900);
}
