# SPDX-License-Identifier: GPL-3.0-or-later
include(GoogleTest)

# Core tests run under a QCoreApplication: they prove the core needs no display.
add_library(dextra_test_main_core STATIC support/main_core.cpp)
target_link_libraries(dextra_test_main_core PUBLIC GTest::gtest Qt6::Core)
# Shared test helpers (clirun.h: dextra-cli as a process).
target_include_directories(dextra_test_main_core PUBLIC support)

# Widget tests run under a QApplication on the offscreen platform, with throw-away QSettings.
if(DEXTRA_BUILD_GUI)
    add_library(dextra_test_main_gui STATIC support/main_gui.cpp)
    target_link_libraries(dextra_test_main_gui PUBLIC GTest::gtest Qt6::Widgets Qt6::Test)
    # waitfor.h: waiting on a workspace that runs against the real-time simulated hand.
    target_include_directories(dextra_test_main_gui PUBLIC support)
endif()

add_subdirectory(core)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/device/CMakeLists.txt)
    add_subdirectory(device)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/play/CMakeLists.txt)
    add_subdirectory(play)
endif()
if(DEXTRA_BUILD_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/widgets/CMakeLists.txt)
    add_subdirectory(widgets)
endif()
if(DEXTRA_BUILD_BENCHMARKS)
    add_subdirectory(bench)
endif()

# The Debian package: built with CPack, its files and runtime dependencies checked (issue #5).
if(DEXTRA_BUILD_GUI)
    add_test(NAME package_contents
             COMMAND bash ${PROJECT_SOURCE_DIR}/packaging/check-package.sh ${CMAKE_BINARY_DIR})
    set_tests_properties(package_contents PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
endif()

# The desktop file and the AppStream metainfo validate (issue #5).
add_test(NAME desktop_files_valid
         COMMAND sh -c "desktop-file-validate \"$0\" && appstreamcli validate --no-net --pedantic \"$1\""
                 ${PROJECT_SOURCE_DIR}/packaging/linux/org.dextra.Studio.desktop
                 ${PROJECT_SOURCE_DIR}/packaging/linux/org.dextra.Studio.metainfo.xml)

# Every user-visible string translated, none unfinished (issue #5).
if(DEXTRA_BUILD_GUI)
    add_test(NAME translations_complete
             COMMAND bash ${PROJECT_SOURCE_DIR}/translations/check-translations.sh
                     $<TARGET_FILE:Qt6::lupdate> ${CMAKE_BINARY_DIR}/translated-sources.lst
                     "${PROJECT_SOURCE_DIR}/core/include:${PROJECT_SOURCE_DIR}/widgets" ${DEXTRA_TS_FILES})
    add_subdirectory(i18n)
endif()
