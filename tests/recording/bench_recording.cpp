// SPDX-License-Identifier: GPL-3.0-or-later
// bench_recording: opening a large log and drawing it. Not a test; run by hand:
//   build/dev/tests/recording/bench_recording [rows (default 10000000)] [file (default: a temporary one)]
// (rows 0 reads the file as it is.)
// Writes a log of the built hand's shape (2 servos, motion block, flex, events) with `rows` rows,
// then times readRecording() and one full-width min/max decimation of every servo column (the
// first picture), and reports the peak resident memory against the numeric data it holds.
#include "dextra/recording/decimation.h"
#include "dextra/recording/recording.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>

#include <cmath>
#include <ctime>
#include <cstdio>
#include <fstream>
#include <string>

namespace {

long peakRssKiB()
{
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind("VmHWM:", 0) == 0)
            return std::stol(line.substr(6));
    return -1;
}

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    const long long rows = argc > 1 ? std::atoll(argv[1]) : 10'000'000;
    QTemporaryDir dir;
    const QString path = argc > 2 ? QString::fromLocal8Bit(argv[2]) : dir.filePath(QStringLiteral("big.csv"));
    if (rows > 0) { // rows 0: read an existing file
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly)) {
            std::fprintf(stderr, "cannot write %s\n", qPrintable(path));
            return 1;
        }
        f.write("# dextra-log 1\n# rate_hz: 1000\n# design: none\n"
                "time_s,id1_ok,id1_position,id1_theta_rad,id1_speed,id1_load,id2_ok,id2_position,id2_theta_rad,"
                "id2_speed,id2_load,flex_time_s,flex1_mv,flex2_mv,event\n");
        QByteArray chunk;
        char line[256];
        for (long long i = 0; i < rows; ++i) {
            const double t = double(i) * 1e-3;
            const int p1 = 2048 + int(200 * std::sin(t)), p2 = 2048 - int(200 * std::sin(t));
            const int n = std::snprintf(line, sizeof line, "%.6f,1,%d,%.6f,%d,%d,1,%d,%.6f,%d,%d,%.6f,%.1f,%.1f,%s\n", t,
                                        p1, 1.5 + p1 * 1e-3, 12, 100, p2, 1.5 - p2 * 1e-3, -12, -100, t, 1200.0,
                                        2600.0, i % 300 == 0 ? "goal 1 2465" : "");
            chunk.append(line, n);
            if (chunk.size() > (1 << 22)) {
                f.write(chunk);
                chunk.clear();
            }
        }
        f.write(chunk);
        f.write("# summary: rows=0\n");
    }
    const long baseline = peakRssKiB();
    QElapsedTimer timer;
    timer.start();
    const std::clock_t cpu0 = std::clock();
    dextra::Result<dextra::Recording> r = dextra::readRecording(path);
    const double readS = timer.nsecsElapsed() * 1e-9;
    const double readCpuS = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
    if (!r) {
        std::fprintf(stderr, "%s\n", qPrintable(r.errorString()));
        return 1;
    }
    timer.restart();
    std::size_t buckets = 0;
    const dextra::ColumnValues &time = r->time();
    for (std::size_t c = 1; c < r->columns.size(); ++c)
        buckets += dextra::decimateMinMax(time, r->columns[c].values, time.front(), time.back(), 1920).size();
    const double drawS = timer.nsecsElapsed() * 1e-9;
    timer.restart();
    // The same with the block summaries the reader keeps, which the workspace's plots use.
    std::size_t blockBuckets = 0;
    for (std::size_t c = 1; c < r->columns.size(); ++c)
        blockBuckets += dextra::decimateMinMax(time, r->columns[c].values, time.front(), time.back(), 1920,
                                               &r->blocks[c]).size();
    const double drawBlocksS = timer.nsecsElapsed() * 1e-9;
    timer.restart();
    // A zoom to a tenth of the recording (what a frame costs while zooming): one column.
    const double mid = time[time.size() / 2];
    const double span = (time.back() - time.front()) / 10;
    const auto zoomed = dextra::decimateMinMax(time, r->columns[2].values, mid - span / 2, mid + span / 2, 1920);
    const double zoomS = timer.nsecsElapsed() * 1e-9;
    const double numericMiB = double(r->rows) * double(r->columns.size()) * 8 / (1 << 20);
    std::printf("rows %zu, file %.0f MiB, numeric data %.0f MiB\n", r->rows, QFile(path).size() / 1048576.0, numericMiB);
    std::printf("read: %.3f s of CPU (this process's own time, whatever else the machine runs)\n", readCpuS);
    std::printf("read %.3f s, first picture (%zu buckets over %zu columns) %.3f s, total %.3f s\n", readS, buckets,
                r->columns.size() - 1, drawS, readS + drawS);
    std::printf("the same from the reader's block summaries (%zu buckets) %.1f ms\n", blockBuckets, drawBlocksS * 1e3);
    std::printf("zoomed frame (one column, a tenth of the time, %zu buckets) %.2f ms\n", zoomed.size(), zoomS * 1e3);
    std::printf("peak RSS %.0f MiB (%.0f MiB before reading) = %.2f x the numeric data\n", peakRssKiB() / 1024.0,
                baseline / 1024.0, (peakRssKiB() - baseline) / 1024.0 / numericMiB);
    return 0;
}
