# SPDX-License-Identifier: GPL-3.0-or-later
# dextra::sim: the simulated hand. Two ST3025s that answer the STS protocol byte-exact and move
# through the design's load model, fault injection, the simulator's transport and flex sensors,
# the replay of a bus capture, and the link factory that makes "sim" mean the simulated hand.
# What dextra-sim, the tests and `--port sim` need; the bus itself never depends on it.
add_library(dextra_sim STATIC
    include/dextra/sim/simhand.h src/simhand.cpp
    include/dextra/sim/simtransport.h src/simtransport.cpp
    include/dextra/sim/replay.h src/replay.cpp
    include/dextra/sim/link.h src/link.cpp
)
add_library(dextra::sim ALIAS dextra_sim)
target_include_directories(dextra_sim PUBLIC include)
target_link_libraries(dextra_sim PUBLIC dextra::bus dextra::design Qt6::Core dextra_options)
dextra_domain(dextra_sim core/sim)
