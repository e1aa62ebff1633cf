# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer harnesses for everything the app parses from outside: the STS byte stream, the
# design file, flex-sensor lines, prediction messages, replay logs, Dextra log CSVs (the
# Recordings reader), LeRobot calibration files, bus captures and servo configuration backups.
#
# libFuzzer needs clang, the main build uses g++: this file is both the main build's entry
# (it builds itself as an ExternalProject with clang, and registers one bounded ctest smoke
# run per target) and, as a project of its own, the clang build of the harnesses with the
# core libraries they test compiled with -fsanitize=fuzzer-no-link,address,undefined.
cmake_minimum_required(VERSION 3.25)

set(DEXTRA_FUZZ_TARGETS fuzz_sts_stream fuzz_design_file fuzz_flex_line fuzz_prediction_message fuzz_replay_log
                        fuzz_recording fuzz_lerobot_calibration fuzz_bus_capture fuzz_config_backup)

if(NOT CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
    # ---- inside the main build ----------------------------------------------------------
    find_program(DEXTRA_FUZZ_CLANGXX NAMES clang++-14 clang++)
    if(NOT DEXTRA_FUZZ_CLANGXX)
        message(WARNING "clang++ not found: the fuzz smoke tests are skipped (packaging/dev.sh installs clang)")
        return()
    endif()
    include(ExternalProject)
    set(_fuzz_binary ${CMAKE_CURRENT_BINARY_DIR}/clang)
    ExternalProject_Add(dextra_fuzzers
        SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}
        BINARY_DIR ${_fuzz_binary}
        CMAKE_GENERATOR Ninja
        CMAKE_ARGS
            -DCMAKE_CXX_COMPILER=${DEXTRA_FUZZ_CLANGXX}
            -DCMAKE_BUILD_TYPE=RelWithDebInfo
            -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
            -DDEXTRA_SOURCE_DIR=${PROJECT_SOURCE_DIR}
        INSTALL_COMMAND ""
        BUILD_ALWAYS ON # the sub-build is incremental; this makes it see edits of the core
        USES_TERMINAL_BUILD ON)
    foreach(target ${DEXTRA_FUZZ_TARGETS})
        add_test(NAME ${target}
            COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-fuzzer.sh ${_fuzz_binary}/${target}
                    ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target} ${CMAKE_CURRENT_BINARY_DIR}/work 15)
        set_tests_properties(${target} PROPERTIES LABELS fuzz TIMEOUT 60)
    endforeach()
    return()
endif()

# ---- the clang project ------------------------------------------------------------------
project(dextra-fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT DEXTRA_SOURCE_DIR)
    get_filename_component(DEXTRA_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
endif()
# The core libraries themselves, built here with clang and instrumented for the fuzzer: the
# harnesses link them as the programs do. dextra_options carries the instrumentation into every
# core target (as it carries the warnings in the main build).
# vptr checks would need the typeinfo of every class the tested objects mention (Transport, …).
set(_sanitizers -fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=all -fno-omit-frame-pointer)
add_library(dextra_options INTERFACE)
target_compile_definitions(dextra_options INTERFACE
    QT_NO_CAST_FROM_ASCII QT_NO_CAST_TO_ASCII QT_NO_URL_CAST_FROM_STRING QT_NO_FOREACH QT_NO_KEYWORDS
    DEXTRA_VERSION="fuzz")
target_compile_options(dextra_options INTERFACE ${_sanitizers} -fsanitize=fuzzer-no-link)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Concurrent SerialPort)
qt_standard_project_setup()
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(NLopt 2.7 REQUIRED CONFIG
    PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx NO_DEFAULT_PATH)
include(${DEXTRA_SOURCE_DIR}/cmake/DextraLayout.cmake)
add_subdirectory(${DEXTRA_SOURCE_DIR}/core ${CMAKE_CURRENT_BINARY_DIR}/core)

foreach(target ${DEXTRA_FUZZ_TARGETS})
    add_executable(${target} ${target}.cpp)
    target_link_libraries(${target} PRIVATE dextra::bus dextra::design dextra::formats dextra::play
                                            dextra::recording dextra::interop)
    target_link_options(${target} PRIVATE ${_sanitizers} -fsanitize=fuzzer)
endforeach()
