# SPDX-License-Identifier: GPL-3.0-or-later
# The servo bus (Feetech STS protocol), the simulated hand, transports, the bus controller,
# the data logger and the speed test (issue #4). Included by core/CMakeLists.txt.
find_package(Qt6 6.4 REQUIRED COMPONENTS SerialPort)
target_sources(dextra_core PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/include/dextra/core/device/stsprotocol.h
    ${CMAKE_CURRENT_LIST_DIR}/include/dextra/core/device/controltable.h
    ${CMAKE_CURRENT_LIST_DIR}/include/dextra/core/device/stsparser.h
    ${CMAKE_CURRENT_LIST_DIR}/include/dextra/core/device/simhand.h
    ${CMAKE_CURRENT_LIST_DIR}/src/device/stsprotocol.cpp
    ${CMAKE_CURRENT_LIST_DIR}/src/device/controltable.cpp
    ${CMAKE_CURRENT_LIST_DIR}/src/device/stsparser.cpp
    ${CMAKE_CURRENT_LIST_DIR}/src/device/simhand.cpp
    ${CMAKE_CURRENT_LIST_DIR}/include/dextra/core/device/transport.h
    ${CMAKE_CURRENT_LIST_DIR}/src/device/transport.cpp
    ${CMAKE_CURRENT_LIST_DIR}/include/dextra/core/device/buscontroller.h
    ${CMAKE_CURRENT_LIST_DIR}/src/device/buscontroller.cpp
    ${CMAKE_CURRENT_LIST_DIR}/include/dextra/core/device/datalogger.h
    ${CMAKE_CURRENT_LIST_DIR}/src/device/datalogger.cpp
    ${CMAKE_CURRENT_LIST_DIR}/include/dextra/core/device/speedtest.h
    ${CMAKE_CURRENT_LIST_DIR}/src/device/speedtest.cpp
    ${CMAKE_CURRENT_LIST_DIR}/include/dextra/core/device/busworker.h
    ${CMAKE_CURRENT_LIST_DIR}/src/device/busworker.cpp
    ${CMAKE_CURRENT_LIST_DIR}/include/dextra/core/device/calibration.h
    ${CMAKE_CURRENT_LIST_DIR}/src/device/calibration.cpp
    ${CMAKE_CURRENT_LIST_DIR}/include/dextra/core/device/flexinput.h
    ${CMAKE_CURRENT_LIST_DIR}/src/device/flexinput.cpp
    ${CMAKE_CURRENT_LIST_DIR}/include/dextra/core/device/realtime.h
    ${CMAKE_CURRENT_LIST_DIR}/src/device/realtime.cpp
)
target_link_libraries(dextra_core PUBLIC Qt6::SerialPort)
