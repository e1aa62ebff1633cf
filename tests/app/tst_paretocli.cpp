// SPDX-License-Identifier: GPL-3.0-or-later
// dextra-cli optimize-design --objective and dextra-cli pareto as scripts use them.
#include <QJsonArray>
#include <QJsonObject>
#include <QList>

#include <gtest/gtest.h>

#include "clirun.h"

namespace {

const QString kDesign = QStringLiteral(DEXTRA_RESOURCES "/designs/table3.json");

using dextra::test::CliRun;

CliRun cli(const QStringList &args)
{
    return dextra::test::runCli(args);
}

using dextra::test::expectOneErrorLine;

double at(const QJsonObject &o, const char *block, const char *key)
{
    return o.value(QLatin1String(block)).toObject().value(QLatin1String(key)).toDouble();
}

const QStringList kLeverBounds{QStringLiteral("--vary"), QStringLiteral("R_A,H"), QStringLiteral("--bound"),
                               QStringLiteral("R_A=0.05:0.15"), QStringLiteral("--max-stroke"), QStringLiteral("1.2")};

} // namespace

TEST(ParetoCli, OptimizeDesignObjectivesImproveTheirOwnNumber)
{
    // time and footprint go down, force goes up, each against the design it started from.
    struct Case
    {
        const char *objective;
        const char *key; ///< the number it optimises, in the output
        bool maximise;
    };
    for (const Case &c : {Case{"time", "stroke_time_s", false}, Case{"force", "force_margin_min", true},
                          Case{"footprint", "footprint_m2", false}}) {
        CliRun r = cli(QStringList{QStringLiteral("optimize-design"), kDesign, QStringLiteral("--objective"),
                                   QLatin1String(c.objective), QStringLiteral("--max-evals"), QStringLiteral("150")}
                       + kLeverBounds);
        ASSERT_EQ(r.exitCode, 0) << c.objective << ": " << r.err.toStdString();
        const QJsonObject o = r.json();
        EXPECT_EQ(o.value(QStringLiteral("objective")).toString(), QLatin1String(c.objective));
        const double before = at(o, "initial", "objective_value");
        const double after = at(o, "optimized", "objective_value");
        if (c.maximise) {
            EXPECT_GE(after, before - 1e-9) << c.objective;
        } else {
            EXPECT_LE(after, before + 1e-9) << c.objective;
        }
        const QJsonObject optimized = o.value(QStringLiteral("optimized")).toObject();
        for (const char *key : {"stroke_time_s", "force_margin_min", "footprint_m2"})
            EXPECT_TRUE(optimized.value(QLatin1String(key)).isDouble()) << c.objective << " " << key;
        EXPECT_TRUE(optimized.value(QStringLiteral("closes")).isBool());
        EXPECT_DOUBLE_EQ(after, optimized.value(QLatin1String(c.key)).toDouble()) << c.objective;
    }
    // The fastest design closes the finger: a stalled stroke's time is not a stroke time.
    CliRun r = cli(QStringList{QStringLiteral("optimize-design"), kDesign, QStringLiteral("--objective"),
                               QStringLiteral("time")}
                   + kLeverBounds);
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.json().value(QStringLiteral("optimized")).toObject().value(QStringLiteral("closes")).toBool());
}

TEST(ParetoCli, OptimizeDesignKeepsJTheDefaultAndRefusesAnUnknownObjective)
{
    CliRun r = cli({QStringLiteral("optimize-design"), kDesign, QStringLiteral("--vary"), QStringLiteral("H,L"),
                    QStringLiteral("--max-evals"), QStringLiteral("60")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_EQ(r.json().value(QStringLiteral("objective")).toString(), QStringLiteral("J"));
    EXPECT_DOUBLE_EQ(at(r.json(), "optimized", "objective_value"),
                     r.json().value(QStringLiteral("optimized")).toObject().value(QStringLiteral("stroke")).toObject()
                         .value(QStringLiteral("cost_j")).toDouble());
    r = cli({QStringLiteral("optimize-design"), kDesign, QStringLiteral("--objective"), QStringLiteral("speed")});
    EXPECT_EQ(r.exitCode, 2);
    expectOneErrorLine(r, "--objective");
}

TEST(ParetoCli, ParetoCsvIsAMonotoneFrontOverTheVariedParameters)
{
    CliRun r = cli(QStringList{QStringLiteral("pareto"), kDesign, QStringLiteral("--points"), QStringLiteral("5"),
                               QStringLiteral("--csv")}
                   + kLeverBounds);
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    QList<QByteArray> lines = r.out.trimmed().split('\n');
    ASSERT_GE(lines.size(), 3) << r.out.toStdString();
    const QList<QByteArray> header = lines.takeFirst().split(',');
    ASSERT_GE(header.size(), 5);
    EXPECT_EQ(header[0], "R_A_m");
    EXPECT_EQ(header[1], "H_m");
    EXPECT_EQ(header[2], "stroke_time_s");
    EXPECT_EQ(header[3], "force_margin_min");
    EXPECT_EQ(header[4], "cost_j");
    double lastTime = 0, lastMargin = -1e300;
    for (const QByteArray &line : lines) {
        const QList<QByteArray> cells = line.split(',');
        ASSERT_EQ(cells.size(), header.size()) << line.toStdString();
        const double rA = cells[0].toDouble(), time = cells[2].toDouble(), margin = cells[3].toDouble();
        EXPECT_GE(rA, 0.05 - 1e-12);
        EXPECT_LE(rA, 0.15 + 1e-12);
        EXPECT_GT(time, lastTime) << line.toStdString();
        EXPECT_GT(margin, lastMargin) << line.toStdString();
        lastTime = time;
        lastMargin = margin;
    }
}

TEST(ParetoCli, ParetoJsonAndBadInput)
{
    CliRun r = cli(QStringList{QStringLiteral("pareto"), kDesign, QStringLiteral("--points"), QStringLiteral("3")}
                   + kLeverBounds);
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonArray points = r.json().value(QStringLiteral("points")).toArray();
    ASSERT_FALSE(points.isEmpty());
    for (const QJsonValue &p : points) {
        EXPECT_TRUE(p.toObject().value(QStringLiteral("closes")).toBool());
        EXPECT_GT(p.toObject().value(QStringLiteral("stroke_time_s")).toDouble(), 0);
    }
    r = cli({QStringLiteral("pareto"), kDesign, QStringLiteral("--points"), QStringLiteral("1")});
    EXPECT_EQ(r.exitCode, 2);
    expectOneErrorLine(r, "--points");
    r = cli({QStringLiteral("pareto"), kDesign, QStringLiteral("--vary"), QStringLiteral("")});
    EXPECT_EQ(r.exitCode, 2);
    expectOneErrorLine(r, "variables");
    r = cli({QStringLiteral("pareto"), kDesign, QStringLiteral("--bound"), QStringLiteral("R_A=0.2:0.1")});
    EXPECT_EQ(r.exitCode, 2);
    expectOneErrorLine(r, "R_A bounds");
}

TEST(ParetoCli, RobustTimeObjectiveReportsTheWorstPrintsStrokeTime)
{
    CliRun r = cli(QStringList{QStringLiteral("optimize-design"), kDesign, QStringLiteral("--objective"),
                               QStringLiteral("robust-time"), QStringLiteral("--max-evals"), QStringLiteral("40")}
                   + kLeverBounds);
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject o = r.json();
    EXPECT_EQ(o.value(QStringLiteral("objective")).toString(), QStringLiteral("robust-time"));
    const double worst = at(o, "optimized", "objective_value");
    EXPECT_GE(worst, at(o, "optimized", "stroke_time_s")); // no print beats its worst one
    EXPECT_LT(worst, 1.0);
    EXPECT_LE(worst, at(o, "initial", "objective_value") + 1e-9);
    EXPECT_FALSE(r.out.contains("nan"));
}
