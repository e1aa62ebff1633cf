# SPDX-License-Identifier: GPL-3.0-or-later
# Widget tests: real synthetic mouse/key events on the Design workspace, offscreen.

add_executable(widgets_tests
    tst_designworkspace.cpp
    tst_handworkspaces.cpp
    tst_about.cpp
    tst_plotwidget.cpp
    $<TARGET_OBJECTS:dextra_resources>
)
target_link_libraries(widgets_tests PRIVATE dextra_widgets dextra_test_main_gui Qt6::Test GTest::gtest)
gtest_discover_tests(widgets_tests
    DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 60)

# Not a ctest: parameter change → canvas + plots repainted, and event-loop stalls while the
# optimiser runs. Run: build-gui/tests/widgets/bench_workspace
add_executable(bench_workspace bench_workspace.cpp $<TARGET_OBJECTS:dextra_resources>)
target_link_libraries(bench_workspace PRIVATE dextra_widgets Qt6::Widgets)
