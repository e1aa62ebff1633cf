# SPDX-License-Identifier: GPL-3.0-or-later
# The Play workspace (issue #6): included by widgets/CMakeLists.txt.
target_sources(dextra_widgets PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/symboldisplay.h
    ${CMAKE_CURRENT_LIST_DIR}/symboldisplay.cpp
    ${CMAKE_CURRENT_LIST_DIR}/latencyhistogram.h
    ${CMAKE_CURRENT_LIST_DIR}/latencyhistogram.cpp
    ${CMAKE_CURRENT_LIST_DIR}/playsettings.h
    ${CMAKE_CURRENT_LIST_DIR}/playworkspace.h
    ${CMAKE_CURRENT_LIST_DIR}/playworkspace.cpp
)
