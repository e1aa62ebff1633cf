// SPDX-License-Identifier: GPL-3.0-or-later
// The servo configuration backup file on arbitrary bytes: refused with a one-line reason, or
// accepted as servos with unique IDs in 0…253, every register of the control table once with
// a value its bytes can hold, and header fields that agree with their registers; what parses
// serialises and parses back to the same backup, serialising that gives the same bytes, and a
// backup never differs from itself.
#include "require.h"
#include "dextra/bus/configbackup.h"
#include "dextra/bus/stsprotocol.h"

#include <cstdint>
#include <set>

using dextra::fuzz::require;
using namespace dextra;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const QByteArray bytes(reinterpret_cast<const char *>(data), qsizetype(size));
    const auto backup = parseConfigBackup(bytes);
    if (!backup) {
        require(!backup.errorString().isEmpty(), "refused without a reason");
        require(!backup.errorString().contains(QLatin1Char('\n')), "a reason of more than one line");
        return 0;
    }
    require(!backup->servos.empty(), "accepted a backup without servos");
    std::set<int> ids;
    for (const ServoBackup &s : backup->servos) {
        require(s.id >= 0 && s.id <= sts::kMaxId, "accepted an ID outside 0…253");
        require(ids.insert(s.id).second, "accepted one ID twice");
        require(s.registers.size() == sts::controlTable().size(), "accepted a servo without every register");
        for (std::size_t i = 0; i < s.registers.size(); ++i) {
            const BackedUpRegister &r = s.registers[i];
            require(r.reg == &sts::controlTable()[i], "registers out of the table's order");
            require(r.reg->encode(r.value).has_value(), "accepted a value the register cannot hold");
        }
        require(s.value(sts::RegId) == s.id, "the ID disagrees with its register");
        require(s.model == (*s.value(sts::RegModelLow) | (*s.value(sts::RegModelHigh) << 8)), "the model disagrees with its registers");
        require(s.value(sts::RegFirmwareMajor) == s.firmwareMajor && s.value(sts::RegFirmwareMinor) == s.firmwareMinor,
                "the firmware disagrees with its registers");
    }
    const QByteArray saved = serializeConfigBackup(*backup);
    const auto again = parseConfigBackup(saved);
    require(again.ok(), "its own output does not parse");
    require(*again == *backup, "parse → serialise → parse changed the backup");
    require(serializeConfigBackup(*again) == saved, "serialising is not stable");
    require(diffConfigBackups(*backup, *again).empty(), "a backup differs from its own copy");
    return 0;
}
