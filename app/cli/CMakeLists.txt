# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(dextra-cli
    main.cpp
    cli.h cli.cpp
    designcommands.cpp
)
# Hand-control subcommands (issue #4) register themselves from their own file.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/handcommands.cpp)
    target_sources(dextra-cli PRIVATE handcommands.cpp)
    target_compile_definitions(dextra-cli PRIVATE DEXTRA_CLI_HAND_COMMANDS)
endif()
# The rock-paper-scissors kiosk (issue #6) likewise.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/playcommands.cpp)
    target_sources(dextra-cli PRIVATE playcommands.cpp)
    target_compile_definitions(dextra-cli PRIVATE DEXTRA_CLI_PLAY_COMMANDS)
endif()
target_link_libraries(dextra-cli PRIVATE dextra_core)
install(TARGETS dextra-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
