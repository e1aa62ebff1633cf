# SPDX-License-Identifier: GPL-3.0-or-later
# dextra::play: the rock-paper-scissors demonstrator. Symbols, the vote, policies, the game
# engine, prediction inputs (UDP, keys, replay), hand outputs (bus or simulator, gesture
# firmware), latency and the play session. QtNetwork for the UDP input.
find_package(Qt6 6.4 REQUIRED COMPONENTS Network)
add_library(dextra_play STATIC
    include/dextra/play/symbol.h src/symbol.cpp
    include/dextra/play/vote.h src/vote.cpp
    include/dextra/play/policy.h src/policy.cpp
    include/dextra/play/game.h src/game.cpp
    include/dextra/play/message.h src/message.cpp
    include/dextra/play/latency.h src/latency.cpp
    include/dextra/play/predictioninput.h src/predictioninput.cpp
    include/dextra/play/udpinput.h src/udpinput.cpp
    include/dextra/play/keyinput.h src/keyinput.cpp
    include/dextra/play/replayinput.h src/replayinput.cpp
    include/dextra/play/handoutput.h src/handoutput.cpp
    include/dextra/play/playsession.h src/playsession.cpp
    include/dextra/play/predictionrecorder.h src/predictionrecorder.cpp
)
add_library(dextra::play ALIAS dextra_play)
target_include_directories(dextra_play PUBLIC include)
target_link_libraries(dextra_play PUBLIC dextra::formats dextra::bus dextra::design Qt6::Core Qt6::Network dextra_options)
dextra_domain(dextra_play core/play)
