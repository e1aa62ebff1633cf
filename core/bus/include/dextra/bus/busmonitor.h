// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/common/result.h"
#include "dextra/formats/capture.h"
#include "dextra/bus/stsparser.h"
#include "dextra/bus/transport.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <vector>

class QFile;
class QIODevice;

namespace dextra {

/// "PING", "READ", "SYNC_WRITE", …; "0x%02X" for a code the protocol does not define.
QString instructionName(int code);
/// What a frame means: instruction, register names and values; for a reply, the values of
/// the registers its request asked for (`request`: that request's raw bytes, may be empty).
QString decodeFrame(const BusFrame &frame, const QByteArray &request = {});

/**
 * The monitor's filters, for the GUI's table and `dextra-cli monitor`. Feed it the frames in
 * bus order: a reply goes with its request, so it passes the instruction filter when its
 * request did.
 */
struct FrameFilter
{
    int id = -1;            ///< only this servo ID; −1 every ID
    int instruction = -1;   ///< only this instruction (and its replies); −1 every one
    bool errorsOnly = false; ///< only rejected bytes and replies with a status bit set

    bool accepts(const BusFrame &frame);

private:
    bool m_requestShown = true;
};

/**
 * Every frame on one bus, for the bus monitor: a bounded ring of the last `capacity` frames
 * (older ones are dropped and counted), each with its time, direction, ID, instruction, raw
 * bytes, checksum verdict, round-trip time and the part of the program that sent it, and an
 * optional capture of every frame to a file (core/formats: capture.h).
 *
 * sent()/received() are called on the bus thread by MonitoredTransport; the readers
 * (framesAfter(), the counters) from any thread.
 */
class BusMonitor
{
public:
    explicit BusMonitor(std::size_t capacity = 10000);
    ~BusMonitor();

    std::size_t capacity() const { return m_capacity; }
    /// Bus thread: who sends the requests from now on ("control", "play", "logger", …).
    void setSource(const QString &source);
    /// Bus thread: the adapter echoes what the host sends (BusOptions::echo). The echo of each
    /// request is then not shown as received bytes; an echo that does not match is.
    void setEchoCancel(bool on) { m_echoCancel = on; }
    /// Bus thread: bytes written to the bus (whole request frames) at `time`.
    void sent(double time, const QByteArray &bytes);
    /// Bus thread: bytes read from the bus at `time` (replies, possibly split or merged).
    void received(double time, const QByteArray &bytes);

    /// Thread-safe: the frames still in the ring with a sequence above `sequence`, oldest first.
    std::vector<BusFrame> framesAfter(std::uint64_t sequence) const;
    /// Thread-safe: frames seen in all, and frames the ring dropped to stay within capacity.
    std::uint64_t seen() const;
    std::uint64_t dropped() const;

    /// Writes every frame from now on to `path` (replaces it); error names the file.
    Status startCapture(const QString &path);
    void stopCapture();

private:
    void add(BusFrame frame);
    void takeReplies(double time, bool lastFrame = false);
    void flushRejected(double time);

    std::size_t m_capacity;
    mutable std::mutex m_mutex;
    std::deque<BusFrame> m_ring;
    std::uint64_t m_seen = 0;
    std::uint64_t m_dropped = 0;
    std::unique_ptr<CaptureWriter> m_capture;
    // Bus thread only:
    QString m_source;
    sts::PacketParser m_parser{sts::PacketParser::Mode::Status};
    sts::ParserCounters m_counted;
    QByteArray m_pending;       ///< bytes received since the last whole reply
    QByteArray m_lastRequest;
    double m_lastRequestTime = 0;
    double m_lastReceived = 0;
    QString m_lastSource;
    bool m_echoCancel = false;
};

/// A transport that shows every byte it carries to a monitor (none: it only passes them on).
class MonitoredTransport : public Transport
{
public:
    explicit MonitoredTransport(std::unique_ptr<Transport> inner);

    /// Bus thread: the monitor from now on, or null.
    void setMonitor(std::shared_ptr<BusMonitor> monitor) { m_monitor = std::move(monitor); }
    BusMonitor *monitor() const { return m_monitor.get(); }

    Status open() override { return m_inner->open(); }
    void close() override { m_inner->close(); }
    bool isOpen() const override { return m_inner->isOpen(); }
    Status write(const QByteArray &bytes) override;
    Result<QByteArray> read(double timeout) override;
    double now() const override { return m_inner->now(); }
    void waitUntil(double t) override { m_inner->waitUntil(t); }
    Status setBaud(int baud) override { return m_inner->setBaud(baud); }
    int baud() const override { return m_inner->baud(); }
    QString description() const override { return m_inner->description(); }

private:
    std::unique_ptr<Transport> m_inner;
    std::shared_ptr<BusMonitor> m_monitor;
};

} // namespace dextra
