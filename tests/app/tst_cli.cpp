// SPDX-License-Identifier: GPL-3.0-or-later
// dextra-cli as scripts use it: a process, its exit code, stdout JSON/CSV and one stderr line.
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cmath>

#include "clirun.h"

namespace {

const QString kDesign = QStringLiteral(DEXTRA_RESOURCES "/designs/table3.json");

using dextra::test::CliRun;

CliRun cli(const QStringList &args)
{
    return dextra::test::runCli(args);
}

using dextra::test::expectOneErrorLine;

QString writeFile(const QTemporaryDir &dir, const char *name, const QByteArray &bytes)
{
    return dextra::test::writeFile(dir, QLatin1String(name), bytes);
}

} // namespace

TEST(Cli, OptimizeTheta0ReproducesTableIV)
{
    CliRun r = cli({QStringLiteral("optimize"), kDesign, QStringLiteral("--theta0"), QStringLiteral("1.5707963267948966")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    QJsonObject o = r.json();
    EXPECT_NEAR(o.value(QStringLiteral("delta_theta_a")).toDouble(), 0.2800, 0.005);
    EXPECT_NEAR(o.value(QStringLiteral("cos_phi0")).toDouble(), 0.9497, 0.005);
    for (const char *key : {"theta_a0", "delta_theta_a", "cos_phi0", "cos_phi_min", "cost_j", "pull_length"})
        EXPECT_TRUE(o.value(QLatin1String(key)).isDouble()) << key;

    // Second row: the short lever, via a design file with R_A = 0.0586.
    QTemporaryDir dir;
    QFile in(kDesign);
    ASSERT_TRUE(in.open(QIODevice::ReadOnly));
    QJsonObject design = QJsonDocument::fromJson(in.readAll()).object();
    design.insert(QStringLiteral("R_A"), 0.0586);
    const QString shortLever = writeFile(dir, "short.json", QJsonDocument(design).toJson());
    r = cli({QStringLiteral("optimize"), shortLever, QStringLiteral("--theta0"), QStringLiteral("2.2547")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    o = r.json();
    EXPECT_NEAR(o.value(QStringLiteral("delta_theta_a")).toDouble(), 0.5409, 0.005);
    EXPECT_NEAR(o.value(QStringLiteral("cos_phi0")).toDouble(), 0.9600, 0.005);
}

TEST(Cli, CommandHelpNamesTheCommandAsTyped)
{
    for (const char *command : {"optimize", "compare", "ports", "log", "play"}) {
        const CliRun r = cli({QLatin1String(command), QStringLiteral("--help")});
        ASSERT_EQ(r.exitCode, 0) << command;
        const QByteArray first = r.out.left(r.out.indexOf('\n'));
        EXPECT_TRUE(first.startsWith("Usage: dextra-cli " + QByteArray(command) + " [options]")) << first.toStdString();
        EXPECT_FALSE(r.out.contains(DEXTRA_CLI_PATH)) << r.out.toStdString(); // not the build's path
        EXPECT_FALSE(r.out.contains("Arguments:")) << r.out.toStdString();
        EXPECT_TRUE(r.out.contains("Options:")) << r.out.toStdString();
    }
    const CliRun compare = cli({QStringLiteral("compare"), QStringLiteral("--help")});
    EXPECT_TRUE(compare.out.startsWith("Usage: dextra-cli compare [options] REFERENCE.json CANDIDATE.json\n"))
        << compare.out.toStdString();
}

TEST(Cli, HelpListsTheExampleDesignsAndTheyReproduceTableIV)
{
    const CliRun help = cli({QStringLiteral("help")});
    ASSERT_EQ(help.exitCode, 0);
    EXPECT_TRUE(help.out.contains("/usr/share/dextra-studio/designs/")) << help.out.toStdString();
    QStringList listed;
    static const QRegularExpression json(QStringLiteral("[A-Za-z0-9_-]+\\.json"));
    for (const QRegularExpressionMatch &m : json.globalMatch(QString::fromUtf8(help.out)))
        if (!listed.contains(m.captured()))
            listed << m.captured();
    listed.sort();
    // Every design the source tree ships is listed, and nothing else (packaging installs them all).
    const QStringList shipped = QDir(QStringLiteral(DEXTRA_RESOURCES "/designs")).entryList({QStringLiteral("*.json")});
    EXPECT_EQ(listed, shipped);
    EXPECT_TRUE(shipped.contains(QStringLiteral("table4-short-lever.json")));

    // The short lever is Table IV's second row: cos φ0 = 0.96 at θ_A0 = 2.2547, Δθ_A = 0.5409 ...
    const QString shortLever = QStringLiteral(DEXTRA_RESOURCES "/designs/table4-short-lever.json");
    CliRun r = cli({QStringLiteral("optimize"), shortLever, QStringLiteral("--theta0"), QStringLiteral("2.2547")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_NEAR(r.json().value(QStringLiteral("cos_phi0")).toDouble(), 0.9600, 0.0005);
    EXPECT_NEAR(r.json().value(QStringLiteral("delta_theta_a")).toDouble(), 0.5409, 0.0005);
    // ... and at equal cos φ0 the built hand's lever is 1.92× as long for 0.52× the stroke.
    r = cli({QStringLiteral("compare"), shortLever, kDesign, QStringLiteral("--match-cos-phi0"), QStringLiteral("0.95")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_NEAR(r.json().value(QStringLiteral("r_a_ratio")).toDouble(), 1.92, 0.005);
    EXPECT_NEAR(r.json().value(QStringLiteral("delta_theta_a_ratio")).toDouble(), 0.52, 0.01);
}

TEST(Cli, OptimizeSweepsAndRefines)
{
    CliRun r = cli({QStringLiteral("optimize"), kDesign, QStringLiteral("--candidates"), QStringLiteral("200")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject o = r.json();
    EXPECT_EQ(o.value(QStringLiteral("candidates")).toInt(), 200);
    EXPECT_TRUE(o.value(QStringLiteral("refined")).toBool());
    EXPECT_LE(o.value(QStringLiteral("cost_j")).toDouble(), o.value(QStringLiteral("grid_cost_j")).toDouble());
    EXPECT_NEAR(o.value(QStringLiteral("theta_a0")).toDouble(), 1.6302, 0.002);
    EXPECT_FALSE(r.out.contains("nan"));
    EXPECT_FALSE(r.out.contains("null"));
}

TEST(Cli, OptimizeReportsTheClosedFormOptimum)
{
    // Table III: the sweep's refined optimum is the chord on a pulley tangent.
    CliRun r = cli({QStringLiteral("optimize"), kDesign});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    QJsonObject o = r.json();
    const QJsonObject a = o.value(QStringLiteral("analytic_optimum")).toObject();
    EXPECT_TRUE(a.value(QStringLiteral("applies")).toBool());
    EXPECT_EQ(a.value(QStringLiteral("binding")).toString(), QStringLiteral("none"));
    EXPECT_FALSE(a.contains(QStringLiteral("reason")));
    const double deltaStar = 2 * std::asin(0.03131 / (2 * 0.1126));
    EXPECT_NEAR(a.value(QStringLiteral("delta_theta_a")).toDouble(), deltaStar, 1e-12);
    EXPECT_NEAR(a.value(QStringLiteral("cos_phi")).toDouble(), std::cos(deltaStar / 2), 1e-12);
    EXPECT_NEAR(o.value(QStringLiteral("delta_theta_a")).toDouble(), deltaStar, 1e-9);
    EXPECT_NEAR(o.value(QStringLiteral("theta_a0")).toDouble(), a.value(QStringLiteral("theta_a0")).toDouble(), 1e-9);
    EXPECT_NEAR(o.value(QStringLiteral("cos_phi0")).toDouble(), 0.99029, 1e-5);
    EXPECT_TRUE(o.value(QStringLiteral("refined_from_analytic")).toBool());

    // A start-angle range that excludes θ_A0*: the closed form names the bound, the sweep sits on it.
    QTemporaryDir dir;
    QFile in(kDesign);
    ASSERT_TRUE(in.open(QIODevice::ReadOnly));
    QJsonObject design = QJsonDocument::fromJson(in.readAll()).object();
    design.insert(QStringLiteral("theta_min"), 1.7);
    r = cli({QStringLiteral("optimize"), writeFile(dir, "narrow.json", QJsonDocument(design).toJson())});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    o = r.json();
    const QJsonObject bound = o.value(QStringLiteral("analytic_optimum")).toObject();
    EXPECT_FALSE(bound.value(QStringLiteral("applies")).toBool());
    EXPECT_EQ(bound.value(QStringLiteral("binding")).toString(), QStringLiteral("start_angle_range"));
    EXPECT_DOUBLE_EQ(bound.value(QStringLiteral("bound_theta_a0")).toDouble(), 1.7);
    EXPECT_TRUE(bound.value(QStringLiteral("reason")).toString().contains(QStringLiteral("θ_min")));
    EXPECT_NEAR(o.value(QStringLiteral("theta_a0")).toDouble(), 1.7, 1e-9);
    EXPECT_GT(o.value(QStringLiteral("delta_theta_a")).toDouble(), deltaStar);
    EXPECT_FALSE(o.value(QStringLiteral("refined_from_analytic")).toBool());
    EXPECT_FALSE(r.out.contains("nan"));
}

TEST(Cli, OptimizeReportsTheLoadAwarePrediction)
{
    // From the firmware's motor-1 extension (θ_A0 = 1.782): the paper's 54 ms limit to limit ± 15 %.
    CliRun r = cli({QStringLiteral("optimize"), kDesign, QStringLiteral("--theta0"), QStringLiteral("1.782")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject one = r.json();
    EXPECT_NEAR(one.value(QStringLiteral("flexion_time_s")).toDouble(), 0.054, 0.15 * 0.054);
    EXPECT_GT(one.value(QStringLiteral("stroke_time_s")).toDouble(), one.value(QStringLiteral("flexion_time_s")).toDouble() + 0.018);
    EXPECT_GT(one.value(QStringLiteral("force_margin_min")).toDouble(), 1);
    EXPECT_TRUE(one.value(QStringLiteral("closes")).toBool());
    EXPECT_FALSE(one.contains(QStringLiteral("load_reason")));
    EXPECT_EQ(one.value(QStringLiteral("servo")).toObject().value(QStringLiteral("model")).toString(), QStringLiteral("ST3025"));

    r = cli({QStringLiteral("optimize"), kDesign, QStringLiteral("--theta0"), QStringLiteral("1.782"),
             QStringLiteral("--fingers"), QStringLiteral("motor1")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject two = r.json();
    EXPECT_GT(two.value(QStringLiteral("flexion_time_s")).toDouble(), one.value(QStringLiteral("flexion_time_s")).toDouble());
    EXPECT_NEAR(two.value(QStringLiteral("force_margin_min")).toDouble(),
                one.value(QStringLiteral("force_margin_min")).toDouble() / 2, 1e-6);

    r = cli({QStringLiteral("optimize"), kDesign, QStringLiteral("--theta0"), QStringLiteral("1.782"),
             QStringLiteral("--servo"), QStringLiteral("STS3215-12V"), QStringLiteral("--voltage"), QStringLiteral("10")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_GT(r.json().value(QStringLiteral("stroke_time_s")).toDouble(), one.value(QStringLiteral("stroke_time_s")).toDouble());

    // A load the servo cannot move: still a result, saying so, with finite numbers.
    QTemporaryDir dir;
    QFile in(kDesign);
    ASSERT_TRUE(in.open(QIODevice::ReadOnly));
    QJsonObject design = QJsonDocument::fromJson(in.readAll()).object();
    design.insert(QStringLiteral("load"), QJsonObject{{QStringLiteral("fingers"),
        QJsonArray{QJsonObject{{QStringLiteral("preload_n"), 500}, {QStringLiteral("stiffness_n_per_m"), 200}}}}});
    r = cli({QStringLiteral("optimize"), writeFile(dir, "heavy.json", QJsonDocument(design).toJson()),
             QStringLiteral("--theta0"), QStringLiteral("1.782")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject heavy = r.json();
    EXPECT_FALSE(heavy.value(QStringLiteral("closes")).toBool());
    EXPECT_TRUE(heavy.value(QStringLiteral("load_reason")).toString().contains(QStringLiteral("stalls")));
    EXPECT_LT(heavy.value(QStringLiteral("force_margin_min")).toDouble(), 1);
    EXPECT_FALSE(r.out.contains("nan"));
    EXPECT_FALSE(r.out.contains("null"));
    EXPECT_FALSE(r.out.contains("inf"));
}

TEST(Cli, PaperSolverReportsItsDeviation)
{
    CliRun r = cli({QStringLiteral("optimize"), kDesign, QStringLiteral("--solver"), QStringLiteral("paper"),
                 QStringLiteral("--step"), QStringLiteral("0.001"), QStringLiteral("--theta0"), QStringLiteral("1.5708")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject o = r.json();
    EXPECT_EQ(o.value(QStringLiteral("solver")).toString(), QStringLiteral("paper"));
    EXPECT_GT(o.value(QStringLiteral("paper_steps")).toInt(), 200);
    EXPECT_LT(std::abs(o.value(QStringLiteral("delta_theta_a_error")).toDouble()), 1e-4);
}

TEST(Cli, UsageErrorsExitTwoWithOneLine)
{
    CliRun r = cli({});
    EXPECT_EQ(r.exitCode, 2);
    expectOneErrorLine(r, "no command given");
    r = cli({QStringLiteral("frobnicate")});
    EXPECT_EQ(r.exitCode, 2);
    expectOneErrorLine(r, "unknown command 'frobnicate'");
    r = cli({QStringLiteral("optimize")});
    EXPECT_EQ(r.exitCode, 2);
    expectOneErrorLine(r, "expected exactly one design file");
    r = cli({QStringLiteral("optimize"), kDesign, QStringLiteral("--candidates"), QStringLiteral("zero")});
    EXPECT_EQ(r.exitCode, 2);
    expectOneErrorLine(r, "--candidates");
    r = cli({QStringLiteral("optimize"), kDesign, QStringLiteral("--solver"), QStringLiteral("magic")});
    EXPECT_EQ(r.exitCode, 2);
    expectOneErrorLine(r, "--solver");
    r = cli({QStringLiteral("optimize"), kDesign, QStringLiteral("--theta0"), QStringLiteral("nan")});
    EXPECT_EQ(r.exitCode, 2);
    expectOneErrorLine(r, "--theta0");
    r = cli({QStringLiteral("optimize"), kDesign, QStringLiteral("--bogus")});
    EXPECT_EQ(r.exitCode, 2);
    expectOneErrorLine(r, "bogus");
    r = cli({QStringLiteral("optimize"), kDesign, QStringLiteral("--servo"), QStringLiteral("MG996")});
    EXPECT_EQ(r.exitCode, 2);
    expectOneErrorLine(r, "--servo: servo model must be one of ST3025");
    r = cli({QStringLiteral("optimize"), kDesign, QStringLiteral("--voltage"), QStringLiteral("5")});
    EXPECT_EQ(r.exitCode, 2);
    expectOneErrorLine(r, "--voltage: servo ST3025: voltage must be in [9, 12.6] V, got 5");
    r = cli({QStringLiteral("optimize"), kDesign, QStringLiteral("--fingers"), QStringLiteral("four")});
    EXPECT_EQ(r.exitCode, 2);
    expectOneErrorLine(r, "--fingers");
    r = cli({QStringLiteral("optimize"), kDesign, QStringLiteral("--friction"), QStringLiteral("-0.2")});
    EXPECT_EQ(r.exitCode, 2);
    expectOneErrorLine(r, "--friction: load.friction must be in [0, 2], got -0.2");
    r = cli({QStringLiteral("export"), kDesign, QStringLiteral("--format"), QStringLiteral("pdf")});
    EXPECT_EQ(r.exitCode, 2);
    expectOneErrorLine(r, "--format");
}

TEST(Cli, InvalidOrInfeasibleDesignsExitOne)
{
    QTemporaryDir dir;
    CliRun r = cli({QStringLiteral("optimize"), dir.filePath(QStringLiteral("missing.json"))});
    EXPECT_EQ(r.exitCode, 1);
    expectOneErrorLine(r, "cannot open");
    r = cli({QStringLiteral("optimize"), writeFile(dir, "broken.json", "{\"format\": \"dextra-design\", ")});
    EXPECT_EQ(r.exitCode, 1);
    expectOneErrorLine(r, "not valid JSON");
    QFile in(kDesign);
    ASSERT_TRUE(in.open(QIODevice::ReadOnly));
    QJsonObject design = QJsonDocument::fromJson(in.readAll()).object();
    design.insert(QStringLiteral("R_B"), -0.008);
    r = cli({QStringLiteral("optimize"), writeFile(dir, "negative.json", QJsonDocument(design).toJson())});
    EXPECT_EQ(r.exitCode, 1);
    expectOneErrorLine(r, "R_B: must be > 0");
    design.insert(QStringLiteral("R_B"), 0.008);
    design.insert(QStringLiteral("target_pull"), 0.5);
    r = cli({QStringLiteral("optimize"), writeFile(dir, "far.json", QJsonDocument(design).toJson())});
    EXPECT_EQ(r.exitCode, 1);
    expectOneErrorLine(r, "unreachable");
    // A 12 cm lever pointing at the pulley centre (θ_A0 = atan2(H, L) = 1.5149) ends 3.5 mm
    // from it, inside R_B; the start-angle range itself stays clear, so the file is valid.
    design.insert(QStringLiteral("target_pull"), 0.03131);
    design.insert(QStringLiteral("R_A"), 0.12);
    design.insert(QStringLiteral("theta_min"), 1.7);
    r = cli({QStringLiteral("optimize"), writeFile(dir, "long.json", QJsonDocument(design).toJson()),
             QStringLiteral("--theta0"), QStringLiteral("1.5149")});
    EXPECT_EQ(r.exitCode, 1);
    expectOneErrorLine(r, "pulley rim");
}

TEST(Cli, SweepJsonAndCsv)
{
    CliRun r = cli({QStringLiteral("sweep"), kDesign, QStringLiteral("--candidates"), QStringLiteral("9"),
                 QStringLiteral("--curve-samples"), QStringLiteral("5")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonArray list = r.json().value(QStringLiteral("candidates")).toArray();
    ASSERT_EQ(list.size(), 9);
    EXPECT_EQ(list.at(0).toObject().value(QStringLiteral("cos_phi_curve")).toArray().size(), 5);
    r = cli({QStringLiteral("sweep"), kDesign, QStringLiteral("--candidates"), QStringLiteral("9"), QStringLiteral("--csv")});
    ASSERT_EQ(r.exitCode, 0);
    EXPECT_EQ(r.out.count('\n'), 2 + 9);
    EXPECT_TRUE(r.out.contains("index,theta_a0_rad,delta_theta_a_rad,cost_j"));
}

TEST(Cli, SimulateSamplesTheStroke)
{
    CliRun r = cli({QStringLiteral("simulate"), kDesign, QStringLiteral("--theta0"), QStringLiteral("1.5708"),
                 QStringLiteral("--sample-step"), QStringLiteral("0.1")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonArray samples = r.json().value(QStringLiteral("samples")).toArray();
    ASSERT_EQ(samples.size(), 4); // 0, 0.1, 0.2, 0.28
    EXPECT_NEAR(samples.last().toObject().value(QStringLiteral("pulled")).toDouble(), 0.03131, 1e-9);
    r = cli({QStringLiteral("simulate"), kDesign, QStringLiteral("--csv")});
    ASSERT_EQ(r.exitCode, 0);
    EXPECT_TRUE(r.out.startsWith("# dextra-design"));
}

TEST(Cli, CompareTableIV)
{
    QTemporaryDir dir;
    QFile in(kDesign);
    ASSERT_TRUE(in.open(QIODevice::ReadOnly));
    QJsonObject design = QJsonDocument::fromJson(in.readAll()).object();
    design.insert(QStringLiteral("R_A"), 0.0586);
    const QString shortLever = writeFile(dir, "short.json", QJsonDocument(design).toJson());
    CliRun r = cli({QStringLiteral("compare"), shortLever, kDesign, QStringLiteral("--match-cos-phi0"), QStringLiteral("0.95")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_NEAR(r.json().value(QStringLiteral("r_a_ratio")).toDouble(), 1.92, 0.005);
    EXPECT_NEAR(r.json().value(QStringLiteral("delta_theta_a_ratio")).toDouble(), 0.52, 0.01);
    r = cli({QStringLiteral("compare"), kDesign});
    EXPECT_EQ(r.exitCode, 2);
}

TEST(Cli, CompareAtAnUnreachableCosPhi0FailsWithOneLine)
{
    // Over this narrow start-angle range cos φ0 stays far above 0.5: no stroke starts there.
    QTemporaryDir dir;
    QFile in(kDesign);
    ASSERT_TRUE(in.open(QIODevice::ReadOnly));
    QJsonObject design = QJsonDocument::fromJson(in.readAll()).object();
    design.insert(QStringLiteral("theta_max"), design.value(QStringLiteral("theta_min")).toDouble() + 0.01);
    const QString narrow = writeFile(dir, "narrow.json", QJsonDocument(design).toJson());
    CliRun r = cli({QStringLiteral("compare"), kDesign, narrow, QStringLiteral("--match-cos-phi0"), QStringLiteral("0.5")});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.out.isEmpty()) << r.out.toStdString();
    const QString err = QString::fromUtf8(r.err).trimmed();
    EXPECT_FALSE(err.isEmpty());
    EXPECT_EQ(err.count(QLatin1Char('\n')), 0) << err.toStdString();
    EXPECT_NE(err.indexOf(QStringLiteral("0.5")), -1) << err.toStdString();
}

TEST(Cli, ExportWritesAtomicallyAndRoundTrips)
{
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("copy.json"));
    CliRun r = cli({QStringLiteral("export"), kDesign, QStringLiteral("--format"), QStringLiteral("json"),
                 QStringLiteral("--out"), out});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_EQ(r.json().value(QStringLiteral("written")).toString(), out);
    CliRun again = cli({QStringLiteral("export"), out, QStringLiteral("--format"), QStringLiteral("json")});
    ASSERT_EQ(again.exitCode, 0);
    QFile written(out);
    ASSERT_TRUE(written.open(QIODevice::ReadOnly));
    EXPECT_EQ(again.out, written.readAll()); // load∘save is stable

    r = cli({QStringLiteral("export"), kDesign, QStringLiteral("--format"), QStringLiteral("firmware")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains("#define DEXTRA_MOTOR1_EXTENSION "));
    EXPECT_TRUE(r.out.contains("#define DEXTRA_MOTOR2_FLEXION "));

    r = cli({QStringLiteral("export"), kDesign, QStringLiteral("--format"), QStringLiteral("sweep-csv"),
             QStringLiteral("--out"), dir.filePath(QStringLiteral("no/such/dir.csv"))});
    EXPECT_EQ(r.exitCode, 1);
    expectOneErrorLine(r, "no/such/dir.csv");
}

TEST(Cli, OptimizeDesignImprovesAndSaves)
{
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("better.json"));
    CliRun r = cli({QStringLiteral("optimize-design"), kDesign, QStringLiteral("--vary"), QStringLiteral("H,L"),
                 QStringLiteral("--max-evals"), QStringLiteral("80"), QStringLiteral("--out"), out});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject o = r.json();
    const double before = o.value(QStringLiteral("initial")).toObject().value(QStringLiteral("stroke")).toObject()
                              .value(QStringLiteral("cost_j")).toDouble();
    const double after = o.value(QStringLiteral("optimized")).toObject().value(QStringLiteral("stroke")).toObject()
                             .value(QStringLiteral("cost_j")).toDouble();
    EXPECT_LE(after, before);
    EXPECT_TRUE(QFile::exists(out));
    r = cli({QStringLiteral("optimize-design"), kDesign, QStringLiteral("--vary"), QStringLiteral("R_C")});
    EXPECT_EQ(r.exitCode, 2);
    expectOneErrorLine(r, "--vary");
    r = cli({QStringLiteral("optimize-design"), kDesign, QStringLiteral("--bound"), QStringLiteral("H=0.2")});
    EXPECT_EQ(r.exitCode, 2);
    expectOneErrorLine(r, "--bound");
}

TEST(Cli, VersionAndHelp)
{
    CliRun r = cli({QStringLiteral("--version")});
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_TRUE(r.out.startsWith("dextra-cli " DEXTRA_VERSION));
    r = cli({QStringLiteral("optimize"), QStringLiteral("--help")});
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_TRUE(r.out.contains("--theta0"));
}
