# SPDX-License-Identifier: GPL-3.0-or-later
# dextra_core: the headless engine. QtCore (plus SerialPort for the bus) at most — never Gui
# or Widgets; the `headless` preset builds it without even looking for them.
add_library(dextra_core STATIC
    include/dextra/core/result.h
    include/dextra/core/geometry.h
    include/dextra/core/design.h
    include/dextra/core/stroke.h
    include/dextra/core/papersolver.h
    include/dextra/core/sweep.h
    include/dextra/core/designoptimizer.h
    include/dextra/core/compare.h
    include/dextra/core/servo.h
    include/dextra/core/designfile.h
    include/dextra/core/exports.h
    src/geometry.cpp
    src/design.cpp
    src/stroke.cpp
    src/papersolver.cpp
    src/sweep.cpp
    src/designoptimizer.cpp
    src/compare.cpp
    src/servo.cpp
    src/designfile.cpp
    src/exports.cpp
)
target_include_directories(dextra_core PUBLIC include)
target_link_libraries(dextra_core
    PUBLIC Qt6::Core Eigen3::Eigen dextra_options
    PRIVATE NLopt::nlopt_cxx)

# The servo bus, the simulated hand and the flex-sensor input (issue #4) add their
# sources here.
include(device.cmake OPTIONAL)
# The rock-paper-scissors game logic, inputs and outputs (issue #6).
include(play.cmake OPTIONAL)
