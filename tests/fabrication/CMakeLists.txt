# SPDX-License-Identifier: GPL-3.0-or-later
# dextra::fabrication: the printable parts read back by the tools that read them (openscad
# renders the source to STL, dxflib reads the DXF, an XML reader the SVG).
add_executable(fabrication_tests
    tst_parts.cpp
    tst_drawings.cpp
)
find_package(PkgConfig REQUIRED)
pkg_check_modules(DXFLIB REQUIRED IMPORTED_TARGET dxflib)
target_link_libraries(fabrication_tests PRIVATE dextra::fabrication dextra_test_main_core PkgConfig::DXFLIB)
dextra_scaled_timeout(_fabrication_timeout 120)
gtest_discover_tests(fabrication_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${_fabrication_timeout})
