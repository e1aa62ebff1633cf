# SPDX-License-Identifier: GPL-3.0-or-later
# Hand-control tests (issue #4): protocol vectors, parser, simulator, bus, logger, speed test,
# and the QSerialPort path against dextra-sim on a pty.
find_package(Qt6 6.4 REQUIRED COMPONENTS Test) # QSignalSpy; QtTest needs no GUI
add_executable(device_tests
    testutil.h
    simprocess.h
    wrappedtransport.h
    tst_stsprotocol.cpp
    tst_stsparser.cpp
    tst_simhand.cpp
    tst_buscontroller.cpp
    tst_logger.cpp
    tst_serialpty.cpp
    tst_busworker.cpp
    tst_handcli.cpp
    tst_calibration.cpp
    tst_flexinput.cpp
)
target_link_libraries(device_tests PRIVATE dextra_core dextra_test_main_core Qt6::Test)
target_compile_definitions(device_tests PRIVATE DEXTRA_SIM_PATH="$<TARGET_FILE:dextra-sim>"
                                                DEXTRA_CLI_PATH="$<TARGET_FILE:dextra-cli>")
add_dependencies(device_tests dextra-sim dextra-cli)
gtest_discover_tests(device_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 60)

# Sync-read rate against dextra-sim over a pty: a benchmark, not a test (not run by ctest).
add_executable(bench_syncread bench_syncread.cpp simprocess.h)
target_link_libraries(bench_syncread PRIVATE dextra_core)
target_compile_definitions(bench_syncread PRIVATE DEXTRA_SIM_PATH="$<TARGET_FILE:dextra-sim>")
add_dependencies(bench_syncread dextra-sim)

# The Control workspace (widgets/control/) under a QApplication on the offscreen platform.
if(DEXTRA_BUILD_GUI)
    add_executable(control_tests tst_controlworkspace.cpp tst_calibrationwizard.cpp $<TARGET_OBJECTS:dextra_resources>)
    target_link_libraries(control_tests PRIVATE dextra_widgets dextra_test_main_gui Qt6::Test Qt6::Widgets)
    gtest_discover_tests(control_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 60
        ENVIRONMENT QT_QPA_PLATFORM=offscreen DISCOVERY_MODE PRE_TEST)
    # GUI frame times while logging at 500 Hz with live plots: a benchmark, not run by ctest.
    add_executable(bench_controlframes bench_controlframes.cpp)
    target_link_libraries(bench_controlframes PRIVATE dextra_widgets Qt6::Widgets)
endif()
