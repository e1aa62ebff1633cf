// SPDX-License-Identifier: GPL-3.0-or-later
// The bus capture (the monitor's file, read back by `dextra-sim --replay`) on arbitrary bytes,
// with and without its header line: no crash, and what is accepted keeps every field in its
// documented range, requests in time order, and writes back to lines that read to the same
// frames. The accepted frames then go through a bus monitor as the bytes of a live bus: each
// frame it lists as whole has a right checksum, and it keeps no more than its ring's size.
#include "require.h"
#include "dextra/bus/busmonitor.h"
#include "dextra/bus/stsprotocol.h"

#include <QBuffer>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

using dextra::fuzz::require;
using namespace dextra;

namespace {

Result<std::vector<CapturedFrame>> read(const QByteArray &bytes)
{
    QBuffer in;
    in.setData(bytes);
    in.open(QIODevice::ReadOnly | QIODevice::Text);
    return readCapture(in, QStringLiteral("fuzz.capture"));
}

void check(const QByteArray &bytes)
{
    const auto r = read(bytes);
    if (!r) {
        require(!r.errorString().isEmpty(), "refused without a reason");
        return;
    }
    const std::vector<CapturedFrame> &frames = r.value();
    double lastRequest = -1;
    int lastLine = 1;
    QByteArray written = QByteArray(kCaptureHeader) + '\n';
    for (const CapturedFrame &c : frames) {
        const BusFrame &f = c.frame;
        require(c.line > lastLine, "line numbers not increasing");
        lastLine = c.line;
        require(std::isfinite(f.time) && f.time >= 0, "a time outside [0, ∞)");
        require(f.roundTrip == -1 || (std::isfinite(f.roundTrip) && f.roundTrip >= 0), "a round trip outside [0, ∞)");
        require(f.id >= -1 && f.id <= 255 && f.code >= -1 && f.code <= 255, "an id or code outside −1…255");
        require(!f.raw.isEmpty(), "a frame without bytes");
        require((f.verdict == BusFrame::Verdict::Ok) == f.reason.isEmpty(), "a verdict and reason that disagree");
        if (f.direction == BusFrame::Direction::Request) {
            require(f.time >= lastRequest, "a request earlier than the one before");
            lastRequest = f.time;
        }
        (void)decodeFrame(f);
        written += captureLine(f) + '\n';
    }
    const auto again = read(written);
    require(bool(again), "a capture written back is refused");
    require(again->size() == frames.size(), "a capture written back has another number of frames");
    for (std::size_t i = 0; i < frames.size(); ++i)
        require((*again)[i].frame == frames[i].frame, "a frame written back reads differently");

    // The same bytes as a live bus: requests sent, replies received.
    BusMonitor monitor(64);
    for (const CapturedFrame &c : frames) {
        if (c.frame.direction == BusFrame::Direction::Request)
            monitor.sent(c.frame.time, c.frame.raw);
        else
            monitor.received(c.frame.time, c.frame.raw);
    }
    const std::vector<BusFrame> seen = monitor.framesAfter(0);
    require(seen.size() <= 64 && monitor.seen() == seen.size() + monitor.dropped(), "the ring outgrew its size");
    for (const BusFrame &f : seen) {
        if (f.verdict != BusFrame::Verdict::Ok)
            continue;
        require(f.raw.size() >= 6 && std::uint8_t(f.raw[0]) == 0xFF && std::uint8_t(f.raw[1]) == 0xFF,
                "a whole frame without its header");
        require(sts::checksum(f.raw.mid(2, f.raw.size() - 3)) == std::uint8_t(f.raw.back()), "a whole frame with a wrong checksum");
        require(!f.decoded.isEmpty(), "a whole frame not decoded");
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const QByteArray bytes(reinterpret_cast<const char *>(data), qsizetype(size));
    check(bytes);
    check(QByteArray(kCaptureHeader) + '\n' + bytes);
    return 0;
}
