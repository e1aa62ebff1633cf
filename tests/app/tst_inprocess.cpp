// SPDX-License-Identifier: GPL-3.0-or-later
// dextra-cli's commands called in process, through the library the program is a main() of:
// the same bytes and exit codes as the spawned program, and the numbers the core computes.
#include "cli.h"
#include "clirun.h"

#include "dextra/design/designfile.h"
#include "dextra/design/operatingpoint.h"
#include "dextra/recording/recording.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace dextra;
using dextra::test::runCli;

namespace {

const QString kTable3 = QStringLiteral(DEXTRA_RESOURCES "/designs/table3.json");

/// One command run in process: its exit code and what it printed.
test::CliRun runInProcess(const QStringList &args)
{
    cli::CapturedOutput captured;
    test::CliRun r;
    r.exitCode = cli::run(QStringList{QStringLiteral("dextra-cli")} + args);
    r.out = captured.out;
    r.err = captured.err;
    return r;
}

} // namespace

TEST(CliInProcess, PrintsWhatTheProgramPrintsAndExitsWithItsCode)
{
    const QList<QStringList> commands{
        {QStringLiteral("help")},
        {QStringLiteral("--version")},
        {QStringLiteral("optimize"), kTable3},
        {QStringLiteral("optimize"), kTable3, QStringLiteral("--theta0"), QStringLiteral("1.8")},
        {QStringLiteral("simulate"), kTable3, QStringLiteral("--samples"), QStringLiteral("5")},
        {QStringLiteral("export"), kTable3, QStringLiteral("--format"), QStringLiteral("header")},
        {QStringLiteral("scan"), QStringLiteral("--port"), QStringLiteral("sim")},
        // Usage errors and an unknown command: one line on stderr, exit 2.
        {QStringLiteral("optimize"), kTable3, QStringLiteral("--theta0"), QStringLiteral("nan")},
        {QStringLiteral("jog"), QStringLiteral("--port"), QStringLiteral("sim"), QStringLiteral("--id"), QStringLiteral("999")},
        {QStringLiteral("no-such-command")},
        // A file that is no design: exit 1.
        {QStringLiteral("optimize"), QStringLiteral("/nonexistent/design.json")},
    };
    for (const QStringList &args : commands) {
        SCOPED_TRACE(args.join(QLatin1Char(' ')).toStdString());
        const test::CliRun inProcess = runInProcess(args);
        const test::CliRun spawned = runCli(args);
        EXPECT_EQ(inProcess.exitCode, spawned.exitCode);
        EXPECT_EQ(inProcess.out, spawned.out);
        EXPECT_EQ(inProcess.err, spawned.err);
        EXPECT_FALSE(inProcess.out.isEmpty() && inProcess.err.isEmpty());
    }
}

TEST(CliInProcess, OptimizePrintsTheOperatingPointTheCoreComputes)
{
    const test::CliRun r = runInProcess({QStringLiteral("optimize"), kTable3, QStringLiteral("--theta0"), QStringLiteral("1.75")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject out = r.json();
    Result<DesignDocument> doc = loadDesignDocument(kTable3);
    ASSERT_TRUE(doc);
    OperatingPointOverrides overrides;
    overrides.thetaA0 = 1.75;
    Result<OperatingPoint> op = operatingPoint(*doc, overrides);
    ASSERT_TRUE(op) << op.errorString().toStdString();
    EXPECT_DOUBLE_EQ(out.value(QStringLiteral("theta_a0")).toDouble(), op->stroke.thetaA0);
    EXPECT_DOUBLE_EQ(out.value(QStringLiteral("delta_theta_a")).toDouble(), op->stroke.deltaThetaA);
    const QJsonArray motors = out.value(QStringLiteral("motors")).toArray();
    ASSERT_EQ(std::size_t(motors.size()), op->poses.size());
    for (qsizetype i = 0; i < motors.size(); ++i) {
        EXPECT_EQ(motors[i].toObject().value(QStringLiteral("extension_step")).toInt(), op->poses[std::size_t(i)].extension);
        EXPECT_EQ(motors[i].toObject().value(QStringLiteral("flexion_step")).toInt(), op->poses[std::size_t(i)].flexion);
    }
}

TEST(CliInProcess, ALogOfTheSimulatedHandIsAFileTheRecordingsRead)
{
    QTemporaryDir dir;
    const QString csv = dir.filePath(QStringLiteral("sim.csv"));
    const test::CliRun r = runInProcess({QStringLiteral("log"), QStringLiteral("--port"), QStringLiteral("sim"),
                                         QStringLiteral("--duration"), QStringLiteral("0.2"), QStringLiteral("--rate"),
                                         QStringLiteral("200"), QStringLiteral("--design"), kTable3, QStringLiteral("--out"), csv});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject summary = r.json();
    Result<Recording> log = readRecording(csv);
    ASSERT_TRUE(log) << log.errorString().toStdString();
    EXPECT_EQ(qint64(log->rows), summary.value(QStringLiteral("rows")).toInteger());
    EXPECT_EQ(log->rows, 40u);
    ASSERT_TRUE(log->design);
    EXPECT_TRUE(log->finished());
    ASSERT_EQ(log->servos.size(), 2u);
    EXPECT_FALSE(log->servos[0].defaultCalibration);
}
