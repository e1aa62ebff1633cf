# SPDX-License-Identifier: GPL-3.0-or-later
# Programs only: each is a thin main over the libraries (core/, widgets/).
add_subdirectory(cli)
if(DEXTRA_BUILD_GUI)
    add_subdirectory(studio)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sim/CMakeLists.txt)
    add_subdirectory(sim)
endif()
