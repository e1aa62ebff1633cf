# SPDX-License-Identifier: GPL-3.0-or-later
# Files compiled into the GUI: icons and the built hand's design (what a new document opens on).
add_library(dextra_resources OBJECT)
qt_add_resources(dextra_resources "dextra"
    PREFIX "/"
    FILES
        designs/table3.json
)
target_link_libraries(dextra_resources PRIVATE Qt6::Core)
