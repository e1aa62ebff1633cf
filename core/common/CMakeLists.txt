# SPDX-License-Identifier: GPL-3.0-or-later
# dextra::common: what every domain shares. Result<T>, the servo's units (encoder steps, the
# step ↔ lever-angle calibration with its soft limits, the ST3025's rated figures) and the one
# helper that spreads CPU work over the machine's cores.
add_library(dextra_common STATIC
    include/dextra/common/result.h
    include/dextra/common/servounits.h src/servounits.cpp
    include/dextra/common/parallel.h src/parallel.cpp
)
add_library(dextra::common ALIAS dextra_common)
target_include_directories(dextra_common PUBLIC include)
target_link_libraries(dextra_common PUBLIC Qt6::Core dextra_options)
dextra_domain(dextra_common core/common)
