# SPDX-License-Identifier: GPL-3.0-or-later
# dextra::design: kinematics, solvers, sweep, optimisation, the design file, exports, servo mapping.
add_executable(design_tests
    tst_kinematics.cpp
    tst_sweep.cpp
    tst_analyticoptimum.cpp
    tst_papersolver.cpp
    tst_designoptimizer.cpp
    tst_pareto.cpp
    tst_designfile.cpp
    tst_exports.cpp
    tst_operatingpoint.cpp
    tst_servo.cpp
    tst_loadmodel.cpp
    tst_tolerance.cpp
    tst_designmap.cpp
)
target_link_libraries(design_tests PRIVATE dextra::design dextra_test_main_core)
target_compile_definitions(design_tests PRIVATE DEXTRA_RESOURCES="${PROJECT_SOURCE_DIR}/resources")
gtest_discover_tests(design_tests DISCOVERY_TIMEOUT 60)

# Benchmarks are programs, not tests: run them by hand (see README), never from ctest.
if(DEXTRA_BUILD_BENCHMARKS)
    add_executable(bench_design bench_design.cpp)
    target_link_libraries(bench_design PRIVATE dextra::design benchmark::benchmark)
    add_executable(bench_tolerance bench_tolerance.cpp)
    target_link_libraries(bench_tolerance PRIVATE dextra::design benchmark::benchmark)
endif()
