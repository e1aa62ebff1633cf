// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cerrno>
#include <cstdio>
#include <cstdlib>

namespace dextra::fuzz {

/// A property every input must keep: when it fails, the harness aborts naming it, and
/// libFuzzer saves the input as a crash (a regression input once it is in the corpus).
inline void require(bool ok, const char *what)
{
    if (!ok) {
        std::fprintf(stderr, "%s: %s\n", program_invocation_short_name, what);
        std::abort();
    }
}

} // namespace dextra::fuzz
