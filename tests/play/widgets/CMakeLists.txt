# SPDX-License-Identifier: GPL-3.0-or-later
# Play workspace widget tests (issue #6): offscreen, synthetic key events, the simulator.
add_executable(play_widgets_tests tst_playworkspace.cpp)
target_link_libraries(play_widgets_tests PRIVATE dextra_widgets dextra_test_main_gui Qt6::Test GTest::gtest)
gtest_discover_tests(play_widgets_tests
    DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 60)
