# SPDX-License-Identifier: GPL-3.0-or-later
# The headless engine, one library per domain: QtCore (plus SerialPort and Network where a
# domain talks to hardware or the network) at most, never Gui or Widgets; the `headless` preset
# builds it without even looking for them. Each folder's target_link_libraries declare the
# dependency graph (README.md shows it); tests/layout checks every include against it. formats
# and common are leaves every domain may use; bus has no edge to design (sim joins the two).
add_subdirectory(common)
add_subdirectory(formats)
add_subdirectory(design)
add_subdirectory(bus)
add_subdirectory(sim)
add_subdirectory(play)
add_subdirectory(fabrication)
add_subdirectory(interop)
add_subdirectory(recording)
