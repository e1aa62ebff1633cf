# SPDX-License-Identifier: GPL-3.0-or-later
# Play tests (issue #6): vote, policies, game engine, messages, UDP input on loopback,
# gesture output bytes, the whole loop on the simulator, recovery after a disconnect, CLI.
find_package(Qt6 6.4 REQUIRED COMPONENTS Test Network)
add_executable(play_tests
    tst_symbolvote.cpp
    tst_policygame.cpp
    tst_message.cpp
    tst_udpinput.cpp
    tst_outputs.cpp
    tst_session.cpp
    tst_playcli.cpp
)
target_link_libraries(play_tests PRIVATE dextra_core dextra_test_main_core Qt6::Test Qt6::Network)
target_compile_definitions(play_tests PRIVATE DEXTRA_CLI_PATH="$<TARGET_FILE:dextra-cli>"
                                              DEXTRA_SIM_PATH="$<TARGET_FILE:dextra-sim>")
add_dependencies(play_tests dextra-cli dextra-sim)
gtest_discover_tests(play_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 60)

if(DEXTRA_BUILD_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/widgets/CMakeLists.txt)
    add_subdirectory(widgets)
endif()
