# SPDX-License-Identifier: GPL-3.0-or-later
# dextra::interop: the models other tools read, checked with those tools (MuJoCo, check_urdf).
add_executable(interop_tests
    tst_lerobot.cpp
    tst_mjcf.cpp
    tst_urdf.cpp
)
# dextra::bus only for its sign-magnitude encoder, the cross-check of the offset limit.
# MuJoCo 2.2 (libmujoco-dev; its CMake config also needs libqhull-dev and the GL headers).
find_package(mujoco REQUIRED)
target_link_libraries(interop_tests PRIVATE dextra::interop dextra::bus dextra_test_main_core mujoco::mujoco)
target_compile_definitions(interop_tests PRIVATE DEXTRA_RESOURCES="${PROJECT_SOURCE_DIR}/resources")
dextra_scaled_timeout(_interop_timeout 120)
gtest_discover_tests(interop_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${_interop_timeout})
