# SPDX-License-Identifier: GPL-3.0-or-later
# dextra_widgets: everything that draws. Links the core; never computes kinematics itself.
add_library(dextra_widgets STATIC
    mainwindow.h mainwindow.cpp
)
target_include_directories(dextra_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dextra_widgets PUBLIC dextra_core Qt6::Widgets dextra_options)
