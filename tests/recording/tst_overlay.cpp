// SPDX-License-Identifier: GPL-3.0-or-later
// Overlays aligned at an event: traces of known motions, their mean ± std band, lost samples
// and the recording's ends as gaps.
#include "dextra/recording/analysis.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace dextra;

namespace {

/// 1 kHz, position = 2000 before each goal to 2465, then rising by `slope` steps/ms for 100 ms.
QByteArray ramps(const std::vector<int> &eventRows, double slope, int lostRow = -1, bool wireTime = false)
{
    QByteArray log = "# dextra-log 1\n# rate_hz: 1000\n# design: none\ntime_s,id1_ok,id1_position,id1_theta_rad,"
                     "flex_time_s,flex1_mv,flex2_mv,event\n";
    for (int i = 0; i < 1000; ++i) {
        int since = -1;
        for (int e : eventRows)
            if (i >= e)
                since = i - e;
        const double p = since < 0 || since > 100 ? 2000 : 2000 + slope * since;
        QByteArray event;
        for (int e : eventRows)
            if (i == e)
                event = wireTime ? "goal 1 2465 wire_end_s=" + QByteArray::number(e * 0.001, 'f', 6) : "goal 1 2465";
        log += QByteArray::number(i * 0.001, 'f', 6) + (i == lostRow ? ",0,,," : ",1," + QByteArray::number(p, 'f', 0) + ",0.1,")
               + ",,," + event + "\n";
    }
    return log + "# summary: rows=1000\n";
}

} // namespace

TEST(Overlay, TracesOfEveryMatchingEventWithTheirMeanAndStd)
{
    Result<Recording> a = parseRecording(ramps({100, 500}, 2), QStringLiteral("a.csv"));
    Result<Recording> b = parseRecording(ramps({300}, 4, 300 + 20, true), QStringLiteral("b.csv"));
    ASSERT_TRUE(a && b) << a.errorString().toStdString() << b.errorString().toStdString();
    Result<AlignedOverlay> o = alignAtEvent({&*a, &*b}, QStringLiteral("id1_position"), QStringLiteral("goal 1 2465"), 0.01, 0.05, 0.001);
    ASSERT_TRUE(o) << o.errorString().toStdString();
    ASSERT_EQ(o->traces.size(), 3u); // two in a, one in b (its wire-time goal matches)
    ASSERT_EQ(o->time.size(), 61u);
    EXPECT_DOUBLE_EQ(o->time[10], 0.0);
    EXPECT_TRUE(o->traces[2].label.startsWith(QStringLiteral("b.csv @ 0.300 s"))) << o->traces[2].label.toStdString();
    // 10 ms after the event: 2000 + 2·10 twice and 2000 + 4·10 once.
    const std::size_t k = 20;
    EXPECT_NEAR(o->traces[0].values[k], 2020, 1e-6);
    EXPECT_NEAR(o->traces[2].values[k], 2040, 1e-6);
    const double mean = (2020 + 2020 + 2040) / 3.0;
    const double sd = std::sqrt(((2020 - mean) * (2020 - mean) * 2 + (2040 - mean) * (2040 - mean)) / 2);
    EXPECT_NEAR(o->mean[k], mean, 1e-6);
    EXPECT_NEAR(o->upper[k] - o->mean[k], sd, 1e-6);
    EXPECT_NEAR(o->mean[k] - o->lower[k], sd, 1e-6);
    // b's lost row at +20 ms is a gap in its trace (and left out of the band), not a value.
    EXPECT_TRUE(std::isnan(o->traces[2].values[30]));
    EXPECT_NEAR(o->mean[30], 2040, 1e-6);
    EXPECT_DOUBLE_EQ(o->upper[30], o->lower[30]);
}

TEST(Overlay, OutsideTheRecordingIsAGapAndBadRequestsSayWhy)
{
    Result<Recording> a = parseRecording(ramps({5}, 2), QStringLiteral("a.csv"));
    ASSERT_TRUE(a);
    Result<AlignedOverlay> o = alignAtEvent({&*a}, QStringLiteral("id1_position"), QStringLiteral("goal 1 2465"), 0.02, 0.01, 0.001);
    ASSERT_TRUE(o) << o.errorString().toStdString();
    EXPECT_TRUE(std::isnan(o->traces[0].values[0])); // 15 ms before the log's start
    EXPECT_TRUE(std::isnan(o->mean[0]));
    EXPECT_NEAR(o->traces[0].values[20], 2000, 1e-9);
    const auto error = [&](const QString &column, const QString &event, double before, double after, double grid) {
        return alignAtEvent({&*a}, column, event, before, after, grid).errorString();
    };
    EXPECT_TRUE(error(QStringLiteral("id9_position"), QStringLiteral("goal 1 2465"), 0, 1, 0.001).contains(QStringLiteral("no column 'id9_position'")));
    EXPECT_TRUE(error(QStringLiteral("id1_position"), QStringLiteral("goal 1 2000"), 0, 1, 0.001).contains(QStringLiteral("no event 'goal 1 2000'")));
    EXPECT_TRUE(error(QStringLiteral("id1_position"), QStringLiteral("goal 1 2465"), -1, 1, 0.001).contains(QStringLiteral("window")));
    EXPECT_TRUE(error(QStringLiteral("id1_position"), QStringLiteral("goal 1 2465"), 0, 1, 0).contains(QStringLiteral("grid")));
    EXPECT_TRUE(error(QStringLiteral("id1_position"), QStringLiteral("goal 1 2465"), 0, 1, 1e-6).contains(QStringLiteral("100000 points")));
}
