# SPDX-License-Identifier: GPL-3.0-or-later
# dextra::shell: the main window that hosts the workspaces. The menus every workspace shares,
# the workspace tabs, the status bar, the About dialog, and the wiring that keeps the Control
# and Play workspaces in step with the open design.
add_library(dextra_shell STATIC
    mainwindow.h mainwindow.cpp
    aboutdialog.h aboutdialog.cpp
    handworkspaces.h handworkspaces.cpp
    recordingstab.h recordingstab.cpp
)
add_library(dextra::shell ALIAS dextra_shell)
target_link_libraries(dextra_shell
    PUBLIC dextra::design_widgets dextra::control_widgets dextra::play_widgets dextra::recording_widgets
           dextra::common_widgets Qt6::Widgets dextra_options
    PRIVATE NLopt::nlopt_cxx dextra::fabrication dextra::sim)
dextra_domain(dextra_shell widgets/shell)
