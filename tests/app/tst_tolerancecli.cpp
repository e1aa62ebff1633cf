// SPDX-License-Identifier: GPL-3.0-or-later
// dextra-cli tolerance and map as scripts use them.
#include <QJsonArray>
#include <QJsonObject>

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

void expectOneErrorLine(const CliRun &r, int exitCode, const char *mustContain)
{
    EXPECT_EQ(r.exitCode, exitCode) << r.err.toStdString();
    dextra::test::expectOneErrorLine(r, mustContain);
}

} // namespace

TEST(ToleranceCli, PrintsTheSpreadAndIsReproducibleWithASeed)
{
    const QStringList args{QStringLiteral("tolerance"), kDesign, QStringLiteral("--samples"), QStringLiteral("2000"),
                           QStringLiteral("--seed"), QStringLiteral("7")};
    const CliRun r = cli(args);
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject o = r.json();
    EXPECT_EQ(o.value(QStringLiteral("samples")).toInt(), 2000);
    EXPECT_DOUBLE_EQ(o.value(QStringLiteral("tolerance_mm")).toDouble(), 0.2);
    EXPECT_EQ(o.value(QStringLiteral("seed")).toString(), QStringLiteral("7"));
    for (const char *key : {"delta_theta_a", "cos_phi0", "stroke_time_s", "force_margin_min", "cost_j"}) {
        const QJsonObject s = o.value(QLatin1String(key)).toObject();
        for (const char *stat : {"mean", "std", "min", "max", "q05", "q95"})
            EXPECT_TRUE(s.value(QLatin1String(stat)).isDouble()) << key << "." << stat;
        EXPECT_LE(s.value(QStringLiteral("min")).toDouble(), s.value(QStringLiteral("q05")).toDouble()) << key;
        EXPECT_LE(s.value(QStringLiteral("q95")).toDouble(), s.value(QStringLiteral("max")).toDouble()) << key;
    }
    const QJsonObject nominal = o.value(QStringLiteral("nominal")).toObject();
    const double delta = nominal.value(QStringLiteral("delta_theta_a")).toDouble();
    EXPECT_NEAR(o.value(QStringLiteral("delta_theta_a")).toObject().value(QStringLiteral("mean")).toDouble(), delta, 0.01);
    EXPECT_GT(o.value(QStringLiteral("delta_theta_a")).toObject().value(QStringLiteral("std")).toDouble(), 0);
    EXPECT_DOUBLE_EQ(o.value(QStringLiteral("feasible_probability")).toDouble(), 1.0);
    EXPECT_GE(o.value(QStringLiteral("robust")).toObject().value(QStringLiteral("worst_cost_j")).toDouble(),
              o.value(QStringLiteral("robust")).toObject().value(QStringLiteral("q95_cost_j")).toDouble());
    const QJsonArray band = o.value(QStringLiteral("cos_phi_band")).toArray();
    ASSERT_EQ(band.size(), 16);
    EXPECT_NEAR(band.last().toObject().value(QStringLiteral("delta_theta_a")).toDouble(), delta, 1e-12);

    // Same seed, other thread count: the same bytes.
    CliRun again = cli(args + QStringList{QStringLiteral("--threads"), QStringLiteral("1")});
    ASSERT_EQ(again.exitCode, 0);
    EXPECT_EQ(again.out, r.out);
    CliRun other = cli({QStringLiteral("tolerance"), kDesign, QStringLiteral("--samples"), QStringLiteral("2000"),
                        QStringLiteral("--seed"), QStringLiteral("8")});
    ASSERT_EQ(other.exitCode, 0);
    EXPECT_NE(other.out, r.out);
}

TEST(ToleranceCli, WiderToleranceWiderSpread)
{
    const auto stdOf = [](const char *mm) {
        const CliRun r = cli({QStringLiteral("tolerance"), kDesign, QStringLiteral("--samples"), QStringLiteral("1000"),
                              QStringLiteral("--tolerance-mm"), QLatin1String(mm), QStringLiteral("--band-points"),
                              QStringLiteral("0")});
        EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
        EXPECT_TRUE(r.json().value(QStringLiteral("cos_phi_band")).toArray().isEmpty());
        return r.json().value(QStringLiteral("delta_theta_a")).toObject().value(QStringLiteral("std")).toDouble();
    };
    EXPECT_NEAR(stdOf("0.5") / stdOf("0.1"), 5.0, 0.5);
}

TEST(ToleranceCli, BadOptionsAreOneLineErrors)
{
    expectOneErrorLine(cli({QStringLiteral("tolerance"), kDesign, QStringLiteral("--tolerance-mm"), QStringLiteral("0")}),
                       2, "tolerance: must be in (0, 5] mm, got 0 mm");
    expectOneErrorLine(cli({QStringLiteral("tolerance"), kDesign, QStringLiteral("--tolerance-mm"), QStringLiteral("-1")}),
                       2, "tolerance");
    expectOneErrorLine(cli({QStringLiteral("tolerance"), kDesign, QStringLiteral("--samples"), QStringLiteral("0")}), 2,
                       "--samples");
    expectOneErrorLine(cli({QStringLiteral("tolerance"), kDesign, QStringLiteral("--seed"), QStringLiteral("x")}), 2,
                       "--seed");
    expectOneErrorLine(cli({QStringLiteral("tolerance"), kDesign, QStringLiteral("--distribution"), QStringLiteral("cauchy")}),
                       2, "--distribution");
    expectOneErrorLine(cli({QStringLiteral("tolerance"), kDesign, QStringLiteral("--theta0"), QStringLiteral("0")}), 1,
                       "theta_a0");
    expectOneErrorLine(cli({QStringLiteral("tolerance")}), 2, "design file");
}

TEST(MapCli, CsvAndJsonOfTheSameMap)
{
    const QStringList args{QStringLiteral("map"), kDesign, QStringLiteral("--x"), QStringLiteral("R_A:0.06:0.14"),
                           QStringLiteral("--y"), QStringLiteral("H:0.10:0.15"), QStringLiteral("--size"),
                           QStringLiteral("8"), QStringLiteral("--result"), QStringLiteral("J")};
    const CliRun json = cli(args);
    ASSERT_EQ(json.exitCode, 0) << json.err.toStdString();
    const QJsonObject o = json.json();
    EXPECT_EQ(o.value(QStringLiteral("result")).toString(), QStringLiteral("J"));
    EXPECT_EQ(o.value(QStringLiteral("x")).toObject().value(QStringLiteral("variable")).toString(), QStringLiteral("R_A"));
    const QJsonArray rows = o.value(QStringLiteral("cells")).toArray();
    ASSERT_EQ(rows.size(), 8);
    ASSERT_EQ(rows.first().toArray().size(), 8);
    // Table III's R_A = 0.1126 is nearest to column 5 (0.11714 m; column 4 is 0.10571 m).
    EXPECT_EQ(o.value(QStringLiteral("current")).toObject().value(QStringLiteral("ix")).toInt(), 5);
    EXPECT_GT(o.value(QStringLiteral("valid_cells")).toInt(), 30);

    const CliRun csv = cli(args + QStringList{QStringLiteral("--csv")});
    ASSERT_EQ(csv.exitCode, 0) << csv.err.toStdString();
    const QList<QByteArray> lines = csv.out.trimmed().split('\n');
    ASSERT_EQ(lines.size(), 65);
    EXPECT_EQ(lines.first(), "x_R_A_m,y_H_m,J,valid");
    // Row iy = 2, column ix = 3 of the JSON is CSV line 1 + 2·8 + 3.
    const QList<QByteArray> fields = lines.at(1 + 2 * 8 + 3).split(',');
    const QJsonValue cell = rows.at(2).toArray().at(3);
    ASSERT_TRUE(cell.isDouble());
    EXPECT_NEAR(fields.at(2).toDouble(), cell.toDouble(), 1e-9 * std::abs(cell.toDouble()));
}

TEST(MapCli, BadAxesAreOneLineErrors)
{
    expectOneErrorLine(cli({QStringLiteral("map"), kDesign, QStringLiteral("--x"), QStringLiteral("Q:0:1")}), 2, "--x");
    expectOneErrorLine(cli({QStringLiteral("map"), kDesign, QStringLiteral("--y"), QStringLiteral("R_A:0.05:0.1")}), 2,
                       "y: must be another variable than x");
    expectOneErrorLine(cli({QStringLiteral("map"), kDesign, QStringLiteral("--x"), QStringLiteral("R_A:0.1:0.05")}), 2,
                       "x range");
    expectOneErrorLine(cli({QStringLiteral("map"), kDesign, QStringLiteral("--size"), QStringLiteral("1")}), 2, "--size");
    expectOneErrorLine(cli({QStringLiteral("map"), kDesign, QStringLiteral("--result"), QStringLiteral("speed")}), 2,
                       "--result");
}
