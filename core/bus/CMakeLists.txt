# SPDX-License-Identifier: GPL-3.0-or-later
# dextra::bus: the hand on its servo bus. The Feetech STS protocol and stream parser, the
# ST3025 control table, transports and links, the bus controller and its worker thread, the
# data logger, servo health and protection, the speed test, calibration, the flex sensor input,
# real-time scheduling and configuration backups (read, diff, restore). It knows servo steps,
# not the design, and not the simulated hand (core/sim).
add_library(dextra_bus STATIC
    include/dextra/bus/stsprotocol.h src/stsprotocol.cpp
    include/dextra/bus/controltable.h src/controltable.cpp
    include/dextra/bus/stsparser.h src/stsparser.cpp
    include/dextra/bus/transport.h src/transport.cpp
    include/dextra/bus/link.h src/link.cpp
    include/dextra/bus/flexsource.h
    src/feedbackcheck.h src/feedbackcheck.cpp
    include/dextra/bus/buscontroller.h src/buscontroller.cpp
    src/calibrationtracker.h src/calibrationtracker.cpp
    src/safetygate.h src/safetygate.cpp
    src/transactor.h src/transactor.cpp
    include/dextra/bus/datalogger.h src/datalogger.cpp
    include/dextra/bus/speedtest.h src/speedtest.cpp
    include/dextra/bus/arrival.h src/arrival.cpp
    include/dextra/bus/session.h src/session.cpp
    include/dextra/bus/busworker.h src/busworker.cpp
    include/dextra/bus/handconnection.h src/handconnection.cpp
    include/dextra/bus/busmonitor.h src/busmonitor.cpp src/monitoredtransport.cpp
    include/dextra/bus/servohealth.h src/servohealth.cpp
    include/dextra/bus/calibration.h src/calibration.cpp
    include/dextra/bus/configbackup.h src/configbackup.cpp
    include/dextra/bus/configrestore.h src/configrestore.cpp
    include/dextra/bus/flexinput.h src/flexinput.cpp
    include/dextra/bus/realtime.h src/realtime.cpp
)
add_library(dextra::bus ALIAS dextra_bus)
target_include_directories(dextra_bus PUBLIC include)
target_link_libraries(dextra_bus PUBLIC dextra::common dextra::formats Qt6::Core Qt6::SerialPort dextra_options)
dextra_domain(dextra_bus core/bus)
