# SPDX-License-Identifier: GPL-3.0-or-later
# dextra::common: Result<T> and the parallel helper every domain uses.
add_executable(common_tests
    tst_result.cpp
    tst_parallel.cpp
)
target_link_libraries(common_tests PRIVATE dextra::common dextra_test_main_core)
gtest_discover_tests(common_tests DISCOVERY_TIMEOUT 30)
