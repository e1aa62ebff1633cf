# SPDX-License-Identifier: GPL-3.0-or-later
# dextra::recording: the log reader on logs the real logger wrote, its refusals of foreign and
# damaged files, a randomised mutation harness, decimation against brute force, as built vs
# as designed.
add_executable(recording_tests
    tst_logreader.cpp
    tst_decimation.cpp
    tst_asbuilt.cpp
    tst_speedtestlog.cpp
    tst_overlay.cpp
)
target_link_libraries(recording_tests PRIVATE dextra::recording dextra::bus dextra::sim dextra_test_main_core)
target_compile_definitions(recording_tests PRIVATE DEXTRA_RESOURCES="${PROJECT_SOURCE_DIR}/resources")
dextra_scaled_timeout(_recording_timeout 120)
gtest_discover_tests(recording_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT ${_recording_timeout})

# Opening a 10⁷-row log and its first picture: a benchmark, not run by ctest.
if(DEXTRA_BUILD_BENCHMARKS)
    add_executable(bench_recording bench_recording.cpp)
    target_link_libraries(bench_recording PRIVATE dextra::recording dextra::sim)
endif()
