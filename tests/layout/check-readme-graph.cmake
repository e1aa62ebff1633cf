# SPDX-License-Identifier: GPL-3.0-or-later
# Fails unless the README's graph of the core is the one target_link_libraries declare: one line
# "<domain> → <the core domains it links>" per core library (none for a leaf), in any order.
#   cmake -DGRAPH=<build>/domain-graph.cmake -DREADME=<README.md> -P check-readme-graph.cmake
cmake_minimum_required(VERSION 3.25)
include(${GRAPH})

set(expected)
foreach(t IN LISTS DEXTRA_DOMAINS)
    if(NOT DEXTRA_FOLDER_${t} MATCHES "^core/([a-z]+)$")
        continue()
    endif()
    set(name ${CMAKE_MATCH_1})
    set(deps)
    foreach(d IN LISTS DEXTRA_LINKS_${t})
        if(DEXTRA_FOLDER_${d} MATCHES "^core/([a-z]+)$")
            list(APPEND deps ${CMAKE_MATCH_1})
        endif()
    endforeach()
    list(SORT deps)
    list(JOIN deps ", " deps)
    if(deps STREQUAL "")
        set(deps "nothing")
    endif()
    list(APPEND expected "${name} → ${deps}")
endforeach()
list(SORT expected)

# The README's lines of that form, spaces between the name and the arrow normalised.
file(STRINGS ${README} lines ENCODING UTF-8 REGEX "^[a-z]+ +→ ")
set(shown)
foreach(line IN LISTS lines)
    string(REGEX REPLACE "^([a-z]+) +→ +" "\\1 → " line "${line}")
    string(REGEX REPLACE " +$" "" line "${line}")
    list(APPEND shown "${line}")
endforeach()
list(SORT shown)

if(NOT shown STREQUAL expected)
    list(JOIN expected "\n" want)
    list(JOIN shown "\n" have)
    message(FATAL_ERROR "README.md's graph of the core is not what the libraries link.\n"
                        "The links say:\n${want}\nThe README says:\n${have}")
endif()
list(LENGTH expected n)
message(STATUS "README.md shows the ${n} core libraries' links as target_link_libraries declare them")
