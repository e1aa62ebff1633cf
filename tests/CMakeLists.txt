# SPDX-License-Identifier: GPL-3.0-or-later
include(GoogleTest)

# Core tests run under a QCoreApplication: they prove the core needs no display.
add_library(dextra_test_main_core STATIC support/main_core.cpp)
target_link_libraries(dextra_test_main_core PUBLIC GTest::gtest Qt6::Core)

add_subdirectory(core)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/device/CMakeLists.txt)
    add_subdirectory(device)
endif()
if(DEXTRA_BUILD_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/widgets/CMakeLists.txt)
    add_subdirectory(widgets)
endif()
if(DEXTRA_BUILD_BENCHMARKS)
    add_subdirectory(bench)
endif()
