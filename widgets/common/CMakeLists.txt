# SPDX-License-Identifier: GPL-3.0-or-later
# dextra::common_widgets: what every workspace uses. The plot widget (the one wrapper around
# Qt Charts, deprecated from Qt 6.10), read-out labels, units, settings, the interface language and
# the long background jobs (BackgroundJob, their thread pool and priority).
add_library(dextra_common_widgets STATIC
    settings.h settings.cpp
    language.h language.cpp
    units.h units.cpp
    plotwidget.h plotwidget.cpp
    readouthost.h readouthost.cpp
    backgroundpool.h backgroundpool.cpp
    backgroundpriority.h backgroundpriority.cpp
    backgroundjob.h backgroundjob.cpp
)
add_library(dextra::common_widgets ALIAS dextra_common_widgets)
target_include_directories(dextra_common_widgets PUBLIC ${PROJECT_SOURCE_DIR}/widgets)
target_link_libraries(dextra_common_widgets
    PUBLIC dextra::common Qt6::Widgets Qt6::Concurrent dextra_options
    PRIVATE Qt6::Charts Qt6::Svg)
dextra_domain(dextra_common_widgets widgets/common)
