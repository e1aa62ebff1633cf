// SPDX-License-Identifier: GPL-3.0-or-later
// The STS stream parser on arbitrary bytes: no crash, no undefined behaviour, and the frames
// it finds do not depend on how the bytes arrive (all at once, byte by byte, or in chunks).
#include "require.h"
#include "dextra/bus/stsparser.h"
#include "dextra/bus/stsprotocol.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

using dextra::fuzz::require;
using namespace dextra::sts;

namespace {

std::vector<Packet> drain(PacketParser &p)
{
    std::vector<Packet> out;
    while (auto f = p.next())
        out.push_back(*f);
    return out;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    if (size < 2)
        return 0;
    // Two control bytes: the parser's mode, the expected LEN byte, and the chunking.
    const auto mode = data[0] & 1 ? PacketParser::Mode::Instruction : PacketParser::Mode::Status;
    const int expectedLen = data[0] & 2 ? data[0] >> 2 : 0;
    std::uint32_t chunking = data[1] | 1u;
    const QByteArray bytes(reinterpret_cast<const char *>(data + 2), qsizetype(size - 2));

    const auto fresh = [&] {
        PacketParser p(mode);
        p.setExpectedLengthByte(expectedLen);
        return p;
    };
    PacketParser whole = fresh();
    whole.feed(bytes);
    const std::vector<Packet> all = drain(whole);

    PacketParser single = fresh();
    std::vector<Packet> bySingle;
    for (qsizetype i = 0; i < bytes.size(); ++i) {
        single.feed(bytes.mid(i, 1));
        for (const Packet &f : drain(single))
            bySingle.push_back(f);
    }

    PacketParser chunked = fresh();
    std::vector<Packet> byChunk;
    for (qsizetype i = 0; i < bytes.size();) {
        chunking = chunking * 1103515245u + 12345u;
        const qsizetype n = 1 + qsizetype((chunking >> 16) % 37);
        chunked.feed(bytes.mid(i, n));
        i += n;
        if (chunking & 0x100) // sometimes a second feed before anyone reads
            continue;
        for (const Packet &f : drain(chunked))
            byChunk.push_back(f);
    }
    for (const Packet &f : drain(chunked))
        byChunk.push_back(f);

    require(all == bySingle, "frames differ when fed byte by byte");
    require(all == byChunk, "frames differ when fed in chunks");
    require(whole.counters().bytes == std::uint64_t(bytes.size()), "bytes fed miscounted");
    require(whole.counters().packets == all.size(), "frames miscounted");
    require(whole.buffered() >= 0 && whole.buffered() <= bytes.size(), "buffered bytes out of range");
    for (const Packet &f : all) {
        require(f.params.size() <= 253, "frame longer than LEN allows");
        if (expectedLen != 0)
            require(f.params.size() + 2 == expectedLen, "frame LEN differs from the expected one");
        if (mode == PacketParser::Mode::Status)
            require(f.code <= 0x7F, "status byte above 0x7F accepted");
    }
    return 0;
}
