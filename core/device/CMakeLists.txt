# SPDX-License-Identifier: GPL-3.0-or-later
# dextra::device: the hand on its servo bus. The Feetech STS protocol and stream parser, the
# ST3025 control table, transports (serial port, in-process wire), the bus controller and its
# worker thread, the simulated hand, the data logger, servo health and protection, the speed
# test, calibration, the flex sensor input, real-time scheduling and configuration backups
# (file, diff, restore).
add_library(dextra_device STATIC
    include/dextra/device/stsprotocol.h src/stsprotocol.cpp
    include/dextra/device/controltable.h src/controltable.cpp
    include/dextra/device/stsparser.h src/stsparser.cpp
    include/dextra/device/simhand.h src/simhand.cpp
    include/dextra/device/transport.h src/transport.cpp
    include/dextra/device/feedbackcheck.h src/feedbackcheck.cpp
    include/dextra/device/buscontroller.h src/buscontroller.cpp
    include/dextra/device/datalogger.h src/datalogger.cpp
    include/dextra/device/speedtest.h src/speedtest.cpp
    include/dextra/device/busworker.h src/busworker.cpp
    include/dextra/device/handconnection.h src/handconnection.cpp
    include/dextra/device/busmonitor.h src/busmonitor.cpp src/bustap.cpp
    include/dextra/device/servohealth.h src/servohealth.cpp
    include/dextra/device/calibration.h src/calibration.cpp
    include/dextra/device/configbackup.h src/configbackup.cpp
    include/dextra/device/configrestore.h src/configrestore.cpp
    include/dextra/device/flexinput.h src/flexinput.cpp
    include/dextra/device/realtime.h src/realtime.cpp
)
add_library(dextra::device ALIAS dextra_device)
target_include_directories(dextra_device PUBLIC include)
target_link_libraries(dextra_device PUBLIC dextra::design Qt6::Core Qt6::SerialPort dextra_options)
dextra_domain(dextra_device core/device)
