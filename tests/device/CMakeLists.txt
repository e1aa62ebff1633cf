# SPDX-License-Identifier: GPL-3.0-or-later
# Hand-control tests (issue #4): protocol vectors, parser, simulator, bus, logger, speed test.
add_executable(device_tests
    tst_stsprotocol.cpp
    tst_stsparser.cpp
    tst_simhand.cpp
    tst_buscontroller.cpp
    tst_logger.cpp
)
target_link_libraries(device_tests PRIVATE dextra_core dextra_test_main_core)
gtest_discover_tests(device_tests DISCOVERY_TIMEOUT 30)
