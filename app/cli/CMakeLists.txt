# SPDX-License-Identifier: GPL-3.0-or-later
# dextra-cli: the design, hand and play subcommands, each family in its own file.
add_executable(dextra-cli
    main.cpp
    cli.h cli.cpp
    guardoptions.h guardoptions.cpp
    designcommands.cpp
    handcommands.cpp
    playcommands.cpp
    recordingcommands.cpp
    interopcommands.cpp
    backupcommands.cpp
    monitorcommands.cpp
    tolerancecommands.cpp
)
target_link_libraries(dextra-cli PRIVATE
    dextra::play dextra::recording dextra::bus dextra::sim dextra::design dextra::interop dextra::fabrication)
dextra_domain(dextra-cli app/cli)
install(TARGETS dextra-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
