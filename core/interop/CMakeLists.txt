# SPDX-License-Identifier: GPL-3.0-or-later
# dextra::interop: the design as other tools read it. MuJoCo (MJCF), URDF with a ros2_control
# fragment, LeRobot's Feetech calibration (both ways). Text formats only: nothing here links
# MuJoCo or ROS; the tests check the files with the real tools.
add_library(dextra_interop STATIC
    include/dextra/interop/lerobot.h src/lerobot.cpp
    include/dextra/interop/mjcf.h src/mjcf.cpp
    include/dextra/interop/motors.h src/motors.cpp
    include/dextra/interop/urdf.h src/urdf.cpp
    src/xmltext.h
)
add_library(dextra::interop ALIAS dextra_interop)
target_include_directories(dextra_interop PUBLIC include)
target_link_libraries(dextra_interop PUBLIC dextra::design dextra::formats)
dextra_domain(dextra_interop core/interop)
