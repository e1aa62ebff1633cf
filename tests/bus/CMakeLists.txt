# SPDX-License-Identifier: GPL-3.0-or-later
# dextra::bus: protocol vectors, parser, controller, session, logger, speed test, calibration,
# flex input, health, backups, and the QSerialPort path against dextra-sim on a pty. The
# simulated hand (core/sim) is the bench the bus is tested on.
find_package(Qt6 6.4 REQUIRED COMPONENTS Test) # QSignalSpy; QtTest needs no GUI
add_executable(bus_tests
    testutil.h
    wrappedtransport.h
    tst_arrival.cpp
    tst_stsprotocol.cpp
    tst_stsparser.cpp
    tst_buscontroller.cpp
    tst_logger.cpp
    tst_speedtest.cpp
    tst_serialpty.cpp
    tst_busworker.cpp
    tst_calibration.cpp
    tst_flexinput.cpp
    tst_safety.cpp
    tst_softlimits.cpp
    tst_configbackup.cpp
    tst_servohealth.cpp
)
target_link_libraries(bus_tests PRIVATE dextra::bus dextra::sim dextra::design dextra_test_main_core Qt6::Test)
target_compile_definitions(bus_tests PRIVATE DEXTRA_SIM_PATH="$<TARGET_FILE:dextra-sim>")
add_dependencies(bus_tests dextra-sim)
dextra_scaled_timeout(_bus_test_timeout 60)
gtest_discover_tests(bus_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT ${_bus_test_timeout})

# Sync-read rate against dextra-sim over a pty: a benchmark, not a test (not run by ctest).
if(DEXTRA_BUILD_BENCHMARKS)
    add_executable(bench_syncread bench_syncread.cpp)
    target_link_libraries(bench_syncread PRIVATE dextra::bus dextra::sim dextra::play)
    target_include_directories(bench_syncread PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
    target_compile_definitions(bench_syncread PRIVATE DEXTRA_SIM_PATH="$<TARGET_FILE:dextra-sim>")
    add_dependencies(bench_syncread dextra-sim)
    # Wrong values accepted and the log rate under injected faults (in-process, long counts).
    add_executable(bench_busfaults bench_busfaults.cpp)
    target_link_libraries(bench_busfaults PRIVATE dextra::bus dextra::sim)
endif()
