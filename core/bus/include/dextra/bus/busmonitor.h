// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/common/result.h"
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

/// One frame on the bus as the monitor saw it.
struct BusFrame
{
    enum class Direction { Request, Reply };
    /// Ok: a whole frame with a right checksum. Rejected: bytes the parser threw away
    /// (a wrong checksum, header or length, garbage), shown raw as they came.
    enum class Verdict { Ok, Rejected };

    std::uint64_t sequence = 0; ///< 1, 2, … in the order seen
    double time = 0;            ///< s on the transport clock
    Direction direction = Direction::Request;
    int id = -1;                ///< −1 for rejected bytes
    int code = -1;              ///< instruction (request) or status byte (reply); −1 if rejected
    QByteArray raw;
    Verdict verdict = Verdict::Ok;
    QString reason;             ///< why bytes were rejected ("checksum", "header", …)
    double roundTrip = -1;      ///< reply: s since its request was sent; −1 unknown
    QString source;             ///< the part of the program that sent the request (a reply: its request's)
    QString decoded;            ///< instruction, register names and decoded values

    bool operator==(const BusFrame &) const = default;
};

/// Bytes as the monitor and captures show them: "FF FF 01 02 01 FB".
QString hexBytes(const QByteArray &bytes);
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
 * optional capture of every frame to a file (format: busmonitor.cpp, the README's "Bus
 * capture").
 *
 * sent()/received() are called on the bus thread by MonitoredTransport; the readers
 * (framesAfter(), the counters) from any thread.
 */
class BusMonitor
{
public:
    static constexpr const char *kCaptureHeader = "# dextra-bus-capture 1";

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
    std::unique_ptr<QFile> m_capture;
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

/// One frame of a capture file as read back, with its line number in the file.
struct CapturedFrame
{
    int line = 0;
    BusFrame frame; ///< every field but `sequence` and `decoded`
};

/// A frame's capture line (without the newline): time_us dir id code verdict rtt_us source
/// bytes (the README's "Bus capture"). readCapture() reads it back to the same frame.
QByteArray captureLine(const BusFrame &frame);

/**
 * Reads a capture file's frames in file order. Error, naming the file, the line and the field,
 * for a file that is not a capture, a line with too few fields, a field out of its range
 * (`id` and `code` 0…255, times and `rtt_us` 0…10^13 µs, so that each is exact as a double), a
 * byte that is not two hex digits, or a request earlier than the request before it.
 */
Result<std::vector<CapturedFrame>> readCapture(QIODevice &in, const QString &name);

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
