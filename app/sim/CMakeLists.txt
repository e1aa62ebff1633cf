# SPDX-License-Identifier: GPL-3.0-or-later
# dextra-sim: the simulated hand on a pseudo-terminal, for the real serial path and
# third-party servo tools.
add_executable(dextra-sim main.cpp)
target_link_libraries(dextra-sim PRIVATE dextra::sim util)
dextra_domain(dextra-sim app/sim)
install(TARGETS dextra-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
