// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "dextra/common/result.h"

#include <QByteArray>
#include <QString>

#include <cstdint>
#include <memory>
#include <vector>

class QFile;
class QIODevice;

/**
 * The bus capture (`# dextra-bus-capture 1`, docs/formats.md §6): every frame the bus monitor
 * saw, one line each, `time_us dir id code verdict rtt_us source bytes`. The monitor writes it
 * (CaptureWriter), `dextra-cli monitor` shows it and `dextra-sim --replay` replays it
 * (readCapture()).
 */
namespace dextra {

inline constexpr char kCaptureHeader[] = "# dextra-bus-capture 1";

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
/// A frame's capture line (without the newline). readCapture() reads it back to the same frame.
QByteArray captureLine(const BusFrame &frame);

/// One frame of a capture file as read back, with its line number in the file.
struct CapturedFrame
{
    int line = 0;
    BusFrame frame; ///< every field but `sequence` and `decoded`
};

/**
 * Reads a capture file's frames in file order. Error, naming the file, the line and the field,
 * for a file that is not a capture, a line with too few fields, a field out of its range
 * (`id` and `code` 0…255, times and `rtt_us` 0…10^13 µs, so that each is exact as a double), a
 * byte that is not two hex digits, or a request earlier than the request before it.
 */
Result<std::vector<CapturedFrame>> readCapture(QIODevice &in, const QString &name);

/**
 * A capture being written, a line per frame as it comes. A write that fails is an error naming
 * the file and the cause (the monitor then stops capturing).
 */
class CaptureWriter
{
public:
    CaptureWriter();
    ~CaptureWriter();
    /// Creates (replaces) `path` and writes the header; error names the file.
    Status open(const QString &path);
    Status write(const BusFrame &frame);
    void close();
    bool isOpen() const;

private:
    std::unique_ptr<QFile> m_file;
};

} // namespace dextra
