# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(tst_core
    tst_kinematics.cpp
    tst_sweep.cpp
    tst_papersolver.cpp
    tst_designoptimizer.cpp
    tst_designfile.cpp
    tst_exports.cpp
    tst_servo.cpp
)
target_link_libraries(tst_core PRIVATE dextra_core dextra_test_main_core)
target_compile_definitions(tst_core PRIVATE
    DEXTRA_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../data"
    DEXTRA_RESOURCES="${PROJECT_SOURCE_DIR}/resources")
gtest_discover_tests(tst_core DISCOVERY_TIMEOUT 60)

# The CLI is tested as scripts use it: as a process, through its exit code and output.
add_executable(tst_cli tst_cli.cpp)
target_link_libraries(tst_cli PRIVATE dextra_core dextra_test_main_core)
add_dependencies(tst_cli dextra-cli)
target_compile_definitions(tst_cli PRIVATE
    DEXTRA_CLI_PATH="$<TARGET_FILE:dextra-cli>"
    DEXTRA_RESOURCES="${PROJECT_SOURCE_DIR}/resources"
    DEXTRA_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../data")
gtest_discover_tests(tst_cli DISCOVERY_TIMEOUT 60)
