# SPDX-License-Identifier: GPL-3.0-or-later
# The headless engine, one library per domain: QtCore (plus SerialPort and Network where a
# domain talks to hardware or the network) at most, never Gui or Widgets; the `headless` preset
# builds it without even looking for them. The dependency graph is play → device → design →
# common (fabrication and interop → design), declared by each folder's target_link_libraries
# and checked by tests/layout.
add_subdirectory(common)
add_subdirectory(formats)
add_subdirectory(design)
add_subdirectory(bus)
add_subdirectory(sim)
add_subdirectory(play)
add_subdirectory(fabrication)
add_subdirectory(interop)
add_subdirectory(recording)
