# SPDX-License-Identifier: GPL-3.0-or-later
# The programs (app/) are tested as scripts use them: as processes, through their exit codes and
# output. dextra-cli's design, hand, play and recording subcommands; the hand ones against
# dextra-sim. tst_inprocess calls the same commands through the dextra_cli library and checks
# they print what the program prints.
find_package(Qt6 6.4 REQUIRED COMPONENTS Test Network)
add_executable(cli_tests
    tst_cli.cpp
    tst_handcli.cpp
    tst_playcli.cpp
    tst_exportcli.cpp
    tst_recordingcli.cpp
    tst_backupcli.cpp
    tst_paretocli.cpp
    tst_tolerancecli.cpp
    tst_inprocess.cpp
)
target_link_libraries(cli_tests PRIVATE dextra::cli dextra_test_main_core Qt6::Test Qt6::Network)
add_dependencies(cli_tests dextra-cli dextra-sim)
target_compile_definitions(cli_tests PRIVATE
    DEXTRA_CLI_PATH="$<TARGET_FILE:dextra-cli>"
    DEXTRA_SIM_PATH="$<TARGET_FILE:dextra-sim>"
    DEXTRA_RESOURCES="${PROJECT_SOURCE_DIR}/resources")
# Real-time figures over ptys are not asserted where sanitizers slow both processes.
if(DEXTRA_ENABLE_ASAN)
    target_compile_definitions(cli_tests PRIVATE DEXTRA_SANITIZED)
endif()
dextra_scaled_timeout(_cli_timeout 60)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${_cli_timeout})
