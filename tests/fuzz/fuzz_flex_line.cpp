// SPDX-License-Identifier: GPL-3.0-or-later
// Flex-sensor lines on arbitrary bytes and column layouts: a line either does not fit the
// format or gives finite numbers, never a NaN or an infinity.
#include "dextra/bus/flexinput.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

using namespace dextra;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    if (size < 1)
        return 0;
    // One control byte picks the columns: time −1…2, value 0…3, a second value −1…2.
    FlexLineFormat format;
    format.timeColumn = int(data[0] & 3) - 1;
    format.valueColumns[0] = int((data[0] >> 2) & 3);
    format.valueColumns[1] = int((data[0] >> 4) & 3) - 1;
    format.valueScale = data[0] & 0x40 ? 5000.0 / 1023.0 : 1.0;
    const QByteArray line(reinterpret_cast<const char *>(data + 1), qsizetype(size - 1));
    const auto parsed = parseFlexLine(line, format);
    if (!parsed)
        return 0;
    const bool finite = std::isfinite(parsed->deviceTime) && std::isfinite(parsed->mv[0]) && std::isfinite(parsed->mv[1]);
    if (!finite || (parsed->hasTime && format.timeColumn < 0)) {
        std::fprintf(stderr, "fuzz_flex_line: accepted %s as time %g, %g mV, %g mV\n", line.constData(),
                     parsed->deviceTime, parsed->mv[0], parsed->mv[1]);
        std::abort();
    }
    return 0;
}
