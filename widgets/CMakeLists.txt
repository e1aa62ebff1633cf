# SPDX-License-Identifier: GPL-3.0-or-later
# dextra_widgets: everything that draws. Links the core; never computes kinematics itself.
# Qt Charts is used by plotwidget.cpp only (deprecated from Qt 6.10: one wrapper to replace).
add_library(dextra_widgets STATIC
    settings.h settings.cpp
    language.h language.cpp
    units.h units.cpp
    designmodel.h designmodel.cpp
    designcommands.h designcommands.cpp
    designcanvas.h designcanvas.cpp
    plotwidget.h plotwidget.cpp
    analysisplots.h analysisplots.cpp
    parameterpanel.h parameterpanel.cpp
    strokepreview.h strokepreview.cpp
    optimizationrunner.h optimizationrunner.cpp
    optimizedialog.h optimizedialog.cpp
    comparepanel.h comparepanel.cpp
    mainwindow.h mainwindow.cpp
    handworkspaces.h handworkspaces.cpp
    aboutdialog.h aboutdialog.cpp
)
# The Control workspace (issue #4) adds its sources from widgets/control/ when present.
include(control/control.cmake OPTIONAL)
# The Play workspace (issue #6) adds its sources from widgets/play/ when present.
include(play/play.cmake OPTIONAL)
target_include_directories(dextra_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dextra_widgets
    PUBLIC dextra_core Qt6::Widgets Qt6::Concurrent dextra_options
    PRIVATE Qt6::Charts Qt6::Svg NLopt::nlopt_cxx)
