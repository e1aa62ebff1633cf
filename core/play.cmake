# SPDX-License-Identifier: GPL-3.0-or-later
# The rock-paper-scissors game (issue #6): symbols, vote, policies, the game engine,
# prediction inputs (UDP, keys, replay), hand outputs (bus/simulator, gesture firmware),
# latency and the play session. Included by core/CMakeLists.txt. QtNetwork for the UDP input.
find_package(Qt6 6.4 REQUIRED COMPONENTS Network SerialPort)
set(_dextra_play ${CMAKE_CURRENT_LIST_DIR}/include/dextra/core/play)
set(_dextra_play_src ${CMAKE_CURRENT_LIST_DIR}/src/play)
target_sources(dextra_core PRIVATE
    ${_dextra_play}/symbol.h ${_dextra_play_src}/symbol.cpp
    ${_dextra_play}/vote.h ${_dextra_play_src}/vote.cpp
    ${_dextra_play}/policy.h ${_dextra_play_src}/policy.cpp
    ${_dextra_play}/game.h ${_dextra_play_src}/game.cpp
    ${_dextra_play}/message.h ${_dextra_play_src}/message.cpp
    ${_dextra_play}/latency.h ${_dextra_play_src}/latency.cpp
    ${_dextra_play}/predictioninput.h ${_dextra_play_src}/predictioninput.cpp
    ${_dextra_play}/udpinput.h ${_dextra_play_src}/udpinput.cpp
    ${_dextra_play}/keyinput.h ${_dextra_play_src}/keyinput.cpp
    ${_dextra_play}/replayinput.h ${_dextra_play_src}/replayinput.cpp
    ${_dextra_play}/handoutput.h ${_dextra_play_src}/handoutput.cpp
    ${_dextra_play}/playsession.h ${_dextra_play_src}/playsession.cpp
    ${_dextra_play}/predictionrecorder.h ${_dextra_play_src}/predictionrecorder.cpp
)
target_link_libraries(dextra_core PUBLIC Qt6::Network Qt6::SerialPort)
