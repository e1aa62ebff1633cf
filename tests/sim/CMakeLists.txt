# SPDX-License-Identifier: GPL-3.0-or-later
# dextra::sim: the simulated hand answers the protocol byte-exact and moves as the paper's hand.
add_executable(sim_tests
    tst_simhand.cpp
)
target_link_libraries(sim_tests PRIVATE dextra::sim dextra_test_main_core)
target_include_directories(sim_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/bus)
dextra_scaled_timeout(_sim_test_timeout 60)
gtest_discover_tests(sim_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT ${_sim_test_timeout})
