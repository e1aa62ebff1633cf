# SPDX-License-Identifier: GPL-3.0-or-later
# The tests mirror the source tree: tests/<domain> for core/<domain>, tests/widgets/<domain> for
# widgets/<domain>, tests/app for the programs; plus the translations, the package and the
# layout itself.
include(GoogleTest)
# Sanitizers slow every test several times (more on a loaded machine): each test's time limit
# is its normal one times this. A limit only catches a hang; no test measures speed.
if(DEXTRA_ENABLE_ASAN)
    set(DEXTRA_TIMEOUT_SCALE 5)
else()
    set(DEXTRA_TIMEOUT_SCALE 1)
endif()
function(dextra_scaled_timeout var seconds)
    math(EXPR scaled "${seconds} * ${DEXTRA_TIMEOUT_SCALE}")
    set(${var} ${scaled} PARENT_SCOPE)
endfunction()
if(DEXTRA_BUILD_BENCHMARKS)
    find_package(benchmark REQUIRED)
endif()

# Core tests run under a QCoreApplication: they prove the core needs no display.
add_library(dextra_test_main_core STATIC support/main_core.cpp)
target_link_libraries(dextra_test_main_core PUBLIC GTest::gtest Qt6::Core dextra_options)
# Shared test helpers: clirun.h (dextra-cli as a process), simprocess.h (dextra-sim on a pty).
target_include_directories(dextra_test_main_core PUBLIC support)

# Widget tests run under a QApplication on the offscreen platform, with throw-away QSettings.
if(DEXTRA_BUILD_GUI)
    add_library(dextra_test_main_gui STATIC support/main_gui.cpp)
    target_link_libraries(dextra_test_main_gui PUBLIC GTest::gtest Qt6::Widgets Qt6::Test)
    # waitfor.h: waiting on a workspace that runs against the real-time simulated hand.
    target_include_directories(dextra_test_main_gui PUBLIC support)
endif()

add_subdirectory(common)
add_subdirectory(formats)
add_subdirectory(design)
add_subdirectory(bus)
add_subdirectory(sim)
add_subdirectory(play)
add_subdirectory(fabrication)
add_subdirectory(interop)
add_subdirectory(recording)
add_subdirectory(app)
if(DEXTRA_BUILD_GUI)
    add_subdirectory(widgets)
    add_subdirectory(i18n)
endif()
add_subdirectory(packaging)
add_subdirectory(layout)
if(DEXTRA_BUILD_FUZZERS)
    add_subdirectory(fuzz)
endif()
