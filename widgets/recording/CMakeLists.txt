# SPDX-License-Identifier: GPL-3.0-or-later
# dextra::recording_widgets: the Recordings workspace. Open logs again, plot them at any length
# (min/max decimation per pixel), zoom, pan, read them with a cursor, export the visible range.
add_library(dextra_recording_widgets STATIC
    recordingplot.h recordingplot.cpp
    recordingsworkspace.h recordingsworkspace.cpp
)
add_library(dextra::recording_widgets ALIAS dextra_recording_widgets)
target_link_libraries(dextra_recording_widgets
    PUBLIC dextra::common_widgets dextra::recording Qt6::Widgets Qt6::Concurrent dextra_options
    PRIVATE Qt6::Svg)
dextra_domain(dextra_recording_widgets widgets/recording)
