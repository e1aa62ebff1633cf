# SPDX-License-Identifier: GPL-3.0-or-later
# dextra::control_widgets: the Control workspace. Servo panels, live plots, the control table,
# calibration and its wizard, the speed test, the bus monitor, servo health, configuration backups.
add_library(dextra_control_widgets STATIC
    controlworkspace.h controlworkspace.cpp
    servopanel.h servopanel.cpp
    speedtestpanel.h speedtestpanel.cpp
    controltablepanel.h controltablepanel.cpp
    calibrationpanel.h calibrationpanel.cpp
    wrappedlabel.h
    overflexbox.h
    calibrationwizard.h calibrationwizard.cpp
    busmonitorpanel.h busmonitorpanel.cpp
    backuppanel.h backuppanel.cpp
    healthpanel.h healthpanel.cpp
)
add_library(dextra::control_widgets ALIAS dextra_control_widgets)
target_link_libraries(dextra_control_widgets
    PUBLIC dextra::common_widgets dextra::recording_widgets dextra::bus dextra::sim dextra::design Qt6::Widgets dextra_options)
dextra_domain(dextra_control_widgets widgets/control)
