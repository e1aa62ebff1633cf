# SPDX-License-Identifier: GPL-3.0-or-later
# dextra::recording: what the hand recorded, read back. The log reader (columnar, memory in
# proportion to the data), min/max decimation for drawing, the summary of a recording and the
# comparison of the measured motion with the design (as built vs as designed).
add_library(dextra_recording STATIC
    include/dextra/recording/recording.h src/recording.cpp
    include/dextra/recording/decimation.h src/decimation.cpp
    include/dextra/recording/analysis.h src/analysis.cpp
)
add_library(dextra::recording ALIAS dextra_recording)
target_include_directories(dextra_recording PUBLIC include)
target_link_libraries(dextra_recording PUBLIC dextra::formats dextra::bus dextra::design Qt6::Core dextra_options)
dextra_domain(dextra_recording core/recording)
