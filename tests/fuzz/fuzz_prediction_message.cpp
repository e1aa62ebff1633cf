// SPDX-License-Identifier: GPL-3.0-or-later
// Prediction messages (a UDP datagram) on arbitrary bytes: a valid message has a confidence
// in [0, 1] and a finite non-negative sender time, and its compact text form parses back to
// the same prediction; anything else is refused with a reason.
#include "require.h"
#include "dextra/play/message.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

using dextra::fuzz::require;
using namespace dextra::play;

namespace {

bool close(double a, double b)
{
    return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)) + 1e-12; // 10 digits in the text form
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const ParsedMessage m = parsePredictionMessage(QByteArrayView(reinterpret_cast<const char *>(data), qsizetype(size)));
    if (m.status != MessageStatus::Valid) {
        require(!m.reason.isEmpty(), "refused without a reason");
        return 0;
    }
    require(size <= std::size_t(kMaxMessageBytes), "accepted a message longer than the limit");
    const Prediction &p = m.prediction;
    require(std::isfinite(p.confidence) && p.confidence >= 0 && p.confidence <= 1, "confidence outside [0, 1]");
    require(!p.senderTime || (std::isfinite(*p.senderTime) && *p.senderTime >= 0), "sender time negative or not finite");
    const ParsedMessage again = parsePredictionMessage(formatPredictionMessage(p));
    require(again.status == MessageStatus::Valid, "its own text form does not parse");
    require(again.prediction.symbol == p.symbol, "the symbol changed in the round trip");
    require(close(again.prediction.confidence, p.confidence), "the confidence changed in the round trip");
    require(again.prediction.senderTime.has_value() == p.senderTime.has_value()
                && (!p.senderTime || close(*again.prediction.senderTime, *p.senderTime)),
            "the sender time changed in the round trip");
    return 0;
}
