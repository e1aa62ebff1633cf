# SPDX-License-Identifier: GPL-3.0-or-later
# The Control workspace (issue #4): included by widgets/CMakeLists.txt.
target_sources(dextra_widgets PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/controlworkspace.h
    ${CMAKE_CURRENT_LIST_DIR}/controlworkspace.cpp
    ${CMAKE_CURRENT_LIST_DIR}/servopanel.h
    ${CMAKE_CURRENT_LIST_DIR}/servopanel.cpp
    ${CMAKE_CURRENT_LIST_DIR}/speedtestpanel.h
    ${CMAKE_CURRENT_LIST_DIR}/speedtestpanel.cpp
    ${CMAKE_CURRENT_LIST_DIR}/controltablepanel.h
    ${CMAKE_CURRENT_LIST_DIR}/controltablepanel.cpp
    ${CMAKE_CURRENT_LIST_DIR}/calibrationpanel.h
    ${CMAKE_CURRENT_LIST_DIR}/calibrationpanel.cpp
    ${CMAKE_CURRENT_LIST_DIR}/wrappedlabel.h
    ${CMAKE_CURRENT_LIST_DIR}/calibrationwizard.h
    ${CMAKE_CURRENT_LIST_DIR}/calibrationwizard.cpp
)
