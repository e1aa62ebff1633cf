# SPDX-License-Identifier: GPL-3.0-or-later
# Files compiled into the GUI: icons and the built hand's design (what a new document opens on).
add_library(dextra_resources OBJECT)
# The application icon lives with the desktop files in packaging/linux; the window uses it too.
set(_dextra_icon ${PROJECT_SOURCE_DIR}/packaging/linux/org.dextra.Studio.svg)
set_source_files_properties(${_dextra_icon} PROPERTIES QT_RESOURCE_ALIAS icons/org.dextra.Studio.svg)
qt_add_resources(dextra_resources "dextra"
    PREFIX "/"
    FILES
        designs/table3.json
        ${_dextra_icon}
)
target_link_libraries(dextra_resources PRIVATE Qt6::Core)
