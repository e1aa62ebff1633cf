# SPDX-License-Identifier: GPL-3.0-or-later
# Benchmarks are programs, not tests: run them by hand (see README), never from ctest.
find_package(benchmark REQUIRED)
add_executable(bench_core bench_core.cpp)
target_link_libraries(bench_core PRIVATE dextra_core benchmark::benchmark)
