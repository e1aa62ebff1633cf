# SPDX-License-Identifier: GPL-3.0-or-later
# dextra::formats: every file the program reads or writes, one home each. Per format its schema
# constants, its reader and its writer side by side, on the shared atomic write, bounded read,
# CSV and JSON helpers. A leaf: it knows no other domain, so the bus, the recordings and the
# design all use it without pulling in each other.
add_library(dextra_formats STATIC
    include/dextra/formats/file.h src/file.cpp
    include/dextra/formats/csv.h src/csv.cpp
    include/dextra/formats/json.h src/json.cpp
    include/dextra/formats/columns.h src/columns.cpp
    include/dextra/formats/log.h src/log.cpp
    include/dextra/formats/speedtesttable.h src/speedtesttable.cpp
    include/dextra/formats/latencylog.h src/latencylog.cpp
    include/dextra/formats/capture.h src/capture.cpp
    include/dextra/formats/annotations.h src/annotations.cpp
    include/dextra/formats/lerobot.h src/lerobot.cpp
)
add_library(dextra::formats ALIAS dextra_formats)
target_include_directories(dextra_formats PUBLIC include)
target_link_libraries(dextra_formats PUBLIC dextra::common Qt6::Core dextra_options)
dextra_domain(dextra_formats core/formats)
