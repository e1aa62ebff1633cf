# SPDX-License-Identifier: GPL-3.0-or-later
qt_add_executable(dextra-studio WIN32 main.cpp $<TARGET_OBJECTS:dextra_resources>)
target_link_libraries(dextra-studio PRIVATE dextra::shell)
dextra_domain(dextra-studio app/studio)
# Where the program is, for `packaging/dev.sh run`: the script asks the build instead of
# assuming a path that moves with the layout.
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/dextra-studio.path CONTENT "$<TARGET_FILE:dextra-studio>\n")
install(TARGETS dextra-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
