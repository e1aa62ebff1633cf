# SPDX-License-Identifier: GPL-3.0-or-later
# dextra::formats: each format's writer read back by its reader, the refusals of damaged files,
# the shared CSV and file helpers. The readers' fuzzers are in tests/fuzz.
add_executable(formats_tests
    tst_log.cpp
    tst_resulttables.cpp
    tst_csv.cpp
    tst_annotations.cpp
)
target_link_libraries(formats_tests PRIVATE dextra::formats dextra_test_main_core)
gtest_discover_tests(formats_tests DISCOVERY_TIMEOUT 30)
