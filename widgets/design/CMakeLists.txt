# SPDX-License-Identifier: GPL-3.0-or-later
# dextra::design_widgets: the Design workspace. The document model with its undo commands, the
# canvas, the analysis plots, the parameter and stroke panels, optimisation and comparison.
add_library(dextra_design_widgets STATIC
    designmodel.h designmodel.cpp
    designcommands.h designcommands.cpp
    designcanvas.h designcanvas.cpp
    analysisplots.h analysisplots.cpp
    tensionplot.h tensionplot.cpp
    parameterpanel.h parameterpanel.cpp
    strokepreview.h strokepreview.cpp
    optimizationrunner.h optimizationrunner.cpp
    optimizedialog.h optimizedialog.cpp
    paretoview.h paretoview.cpp
    comparepanel.h comparepanel.cpp
    designworkspace.h designworkspace.cpp
    partsexport.h partsexport.cpp
    measuredstroke.h measuredstroke.cpp
    designmapview.h designmapview.cpp
    tolerancepanel.h tolerancepanel.cpp
)
add_library(dextra::design_widgets ALIAS dextra_design_widgets)
target_link_libraries(dextra_design_widgets
    PUBLIC dextra::common_widgets dextra::design dextra::fabrication dextra::interop Qt6::Widgets Qt6::Concurrent
        dextra_options
    PRIVATE Qt6::Svg)
dextra_domain(dextra_design_widgets widgets/design)
