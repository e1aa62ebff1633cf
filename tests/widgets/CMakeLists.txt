# SPDX-License-Identifier: GPL-3.0-or-later
# Widget tests: real synthetic mouse and key events on the offscreen platform, one folder per
# widgets/ domain. Three executables keep the link count of the build low: the window with the
# Design and Recordings workspaces (shell/, design/, recording/, common/), the Control
# workspace, the Play workspace.
dextra_scaled_timeout(_widget_timeout 60)
set(_dextra_offscreen ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT ${_widget_timeout})

add_executable(widgets_tests
    common/tst_plotwidget.cpp
    common/tst_backgroundjob.cpp
    design/tst_designcanvas.cpp
    design/tst_designparameters.cpp
    design/tst_designfeasibility.cpp
    design/tst_designanalysisviews.cpp
    design/tst_designlayout.cpp
    design/tst_designworkers.cpp
    design/tst_designfiles.cpp
    design/tst_designcompare.cpp
    design/tst_designexports.cpp
    design/tst_partsexport.cpp
    design/tst_paretoview.cpp
    design/tst_designmapview.cpp
    shell/tst_handworkspaces.cpp
    shell/tst_about.cpp
    recording/tst_recordingsworkspace.cpp
    $<TARGET_OBJECTS:dextra_resources>
)
target_link_libraries(widgets_tests PRIVATE dextra::shell dextra::sim dextra_test_main_gui Qt6::Test GTest::gtest)
# The window's operating point against what dextra-cli plays with the saved file.
target_compile_definitions(widgets_tests PRIVATE DEXTRA_CLI_PATH="$<TARGET_FILE:dextra-cli>")
add_dependencies(widgets_tests dextra-cli)
gtest_discover_tests(widgets_tests DISCOVERY_MODE PRE_TEST PROPERTIES ${_dextra_offscreen})

add_executable(control_tests
    control/tst_controlconnect.cpp
    control/tst_controlmotion.cpp
    control/tst_controlsetup.cpp
    control/tst_controlrecording.cpp
    control/tst_controlspeedtest.cpp
    control/tst_controlbusmonitor.cpp
    control/tst_controlwindow.cpp
    control/tst_calibrationwizard.cpp
    control/tst_healthpanel.cpp
    $<TARGET_OBJECTS:dextra_resources>
)
target_link_libraries(control_tests PRIVATE dextra::shell dextra::sim dextra_test_main_gui Qt6::Test)
gtest_discover_tests(control_tests DISCOVERY_TIMEOUT 30 DISCOVERY_MODE PRE_TEST PROPERTIES ${_dextra_offscreen})

add_executable(play_widgets_tests play/tst_playworkspace.cpp)
target_link_libraries(play_widgets_tests PRIVATE dextra::play_widgets dextra::sim dextra_test_main_gui Qt6::Test GTest::gtest)
gtest_discover_tests(play_widgets_tests DISCOVERY_MODE PRE_TEST PROPERTIES ${_dextra_offscreen})

# Benchmarks, not ctests (see the README): parameter change → canvas and plots repainted and
# event-loop stalls while the optimiser runs; GUI frame times while logging at 500 Hz; a large
# log's first picture in the Recordings workspace; the whole window on one link to dextra-sim.
if(DEXTRA_BUILD_BENCHMARKS)
    add_executable(bench_workspace design/bench_workspace.cpp $<TARGET_OBJECTS:dextra_resources>)
    target_link_libraries(bench_workspace PRIVATE dextra::shell)
    target_include_directories(bench_workspace PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
    add_executable(bench_controlframes control/bench_controlframes.cpp)
    target_link_libraries(bench_controlframes PRIVATE dextra::control_widgets)
    target_include_directories(bench_controlframes PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
    add_executable(bench_firstpicture recording/bench_firstpicture.cpp)
    target_link_libraries(bench_firstpicture PRIVATE dextra::recording_widgets Qt6::Test)
    # The whole window on one link to dextra-sim: logging at 1 kHz, Play throwing, the monitor.
    add_executable(bench_handworkspaces shell/bench_handworkspaces.cpp)
    target_link_libraries(bench_handworkspaces PRIVATE dextra::shell)
    target_include_directories(bench_handworkspaces PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
    target_compile_definitions(bench_handworkspaces PRIVATE DEXTRA_SIM_PATH="$<TARGET_FILE:dextra-sim>")
    add_dependencies(bench_handworkspaces dextra-sim)
endif()
