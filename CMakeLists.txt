# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.25)
project(dextra-studio
    VERSION 0.1.0
    DESCRIPTION "Design, control and play with the Dextra tendon-driven robotic hand"
    HOMEPAGE_URL "https://sensorsini.github.io/dextra-robot-hand"
    LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DEXTRA_BUILD_GUI "Build the Qt Widgets application and its tests" ON)
option(DEXTRA_BUILD_BENCHMARKS "Build the Google Benchmark programs (not run by ctest); the dev preset turns it on" OFF)
option(DEXTRA_ENABLE_ASAN "Build with AddressSanitizer and UBSan" OFF)
option(DEXTRA_BUILD_FUZZERS "Build the libFuzzer harnesses (clang) and run each briefly in ctest; the dev preset turns it on" OFF)
include(CTest)

# Dependencies: Debian 12 packages only (see packaging/dev.sh for the package names).
set(_dextra_qt_components Core Concurrent SerialPort)
if(DEXTRA_BUILD_GUI)
    list(APPEND _dextra_qt_components Gui Widgets Charts Svg Test LinguistTools)
endif()
find_package(Qt6 6.4 REQUIRED COMPONENTS ${_dextra_qt_components})
qt_standard_project_setup()
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# Debian ships the C++-enabled NLopt build (nlopt.hpp) in its own config folder.
find_package(NLopt 2.7 REQUIRED CONFIG
    PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx NO_DEFAULT_PATH)
if(BUILD_TESTING)
    find_package(GTest REQUIRED)
endif()

# Warnings and strict-Qt defines live on one interface target that every project target links.
add_library(dextra_options INTERFACE)
target_compile_options(dextra_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
target_compile_definitions(dextra_options INTERFACE
    QT_NO_CAST_FROM_ASCII QT_NO_CAST_TO_ASCII QT_NO_URL_CAST_FROM_STRING QT_NO_FOREACH
    QT_NO_KEYWORDS QT_DISABLE_DEPRECATED_BEFORE=0x060400
    DEXTRA_VERSION="${PROJECT_VERSION}")
if(DEXTRA_ENABLE_ASAN)
    # A UBSan finding halts the test (and fails CI) instead of printing and going on;
    # libstdc++'s assertions add the bounds checks ASan cannot see (an index inside a vector's
    # capacity but past its size).
    target_compile_options(dextra_options INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all
                                                    -fno-omit-frame-pointer)
    target_compile_definitions(dextra_options INTERFACE _GLIBCXX_ASSERTIONS)
    target_link_options(dextra_options INTERFACE -fsanitize=address,undefined)
endif()

include(cmake/DextraLayout.cmake)
add_subdirectory(core)
if(DEXTRA_BUILD_GUI)
    add_subdirectory(resources)
    add_subdirectory(widgets)
endif()
add_subdirectory(app)
if(DEXTRA_BUILD_GUI)
    include(translations/translations.cmake)
endif()
if(BUILD_TESTING)
    add_subdirectory(tests)
endif()
include(packaging/packaging.cmake)
# Written last, when every target and its links are known.
dextra_write_domain_graph(${CMAKE_BINARY_DIR}/domain-graph.cmake)
