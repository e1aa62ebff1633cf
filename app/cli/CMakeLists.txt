# SPDX-License-Identifier: GPL-3.0-or-later
# dextra_cli: the commands of dextra-cli as a library, each family in its own file, on the
# option-to-spec mapping (options.h) and the JSON of core types (json.h). dextra-cli is its
# main(); the tests run the commands in process as well as the program.
add_library(dextra_cli STATIC
    cli.h cli.cpp
    options.h options.cpp
    json.h json.cpp
    guardoptions.h guardoptions.cpp
    toolexport.h
    designcommands.cpp
    handcommands.cpp
    playcommands.cpp
    recordingcommands.cpp
    interopcommands.cpp
    backupcommands.cpp
    monitorcommands.cpp
    tolerancecommands.cpp
)
add_library(dextra::cli ALIAS dextra_cli)
target_include_directories(dextra_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dextra_cli PUBLIC
    dextra::play dextra::recording dextra::bus dextra::sim dextra::design dextra::interop dextra::fabrication dextra::formats)
dextra_domain(dextra_cli app/cli)

add_executable(dextra-cli main.cpp)
target_link_libraries(dextra-cli PRIVATE dextra::cli)
install(TARGETS dextra-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
