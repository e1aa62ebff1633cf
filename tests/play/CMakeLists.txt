# SPDX-License-Identifier: GPL-3.0-or-later
# dextra::play: vote, policies, game engine, messages, UDP input on loopback, gesture output
# bytes, the whole loop on the simulator, recovery after a disconnect.
find_package(Qt6 6.4 REQUIRED COMPONENTS Test Network)
add_executable(play_tests
    tst_symbolvote.cpp
    tst_policygame.cpp
    tst_message.cpp
    tst_udpinput.cpp
    tst_outputs.cpp
    tst_session.cpp
)
target_link_libraries(play_tests PRIVATE dextra::play dextra::sim dextra_test_main_core Qt6::Test Qt6::Network)
dextra_scaled_timeout(_play_timeout 60)
gtest_discover_tests(play_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT ${_play_timeout})
