# SPDX-License-Identifier: GPL-3.0-or-later
# The layout is the architecture: every domain includes only what its target links.
set(_dextra_graph ${CMAKE_BINARY_DIR}/domain-graph.cmake)
add_test(NAME layout_dependencies
         COMMAND ${CMAKE_COMMAND} -DGRAPH=${_dextra_graph} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check-dependencies.cmake)
# The check can fail: a bus file that includes the design is refused, naming both.
add_test(NAME layout_dependencies_refuse_violation
         COMMAND ${CMAKE_COMMAND} -DGRAPH=${_dextra_graph} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DEXTRA_FILE=${CMAKE_CURRENT_SOURCE_DIR}/violation/bus_includes_design.h
                 -DEXTRA_FOLDER=core/bus
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check-dependencies.cmake)
set_tests_properties(layout_dependencies_refuse_violation PROPERTIES
    PASS_REGULAR_EXPRESSION "bus_includes_design.h: dextra_bus may not include \"dextra/design/design.h\" of dextra_design.*1 include\\(s\\) outside the dependency graph")
# The README's graph of the core is the one the libraries link.
add_test(NAME layout_readme_graph
         COMMAND ${CMAKE_COMMAND} -DGRAPH=${_dextra_graph} -DREADME=${PROJECT_SOURCE_DIR}/README.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check-readme-graph.cmake)
# Every page and section the code cites is in the repository.
add_test(NAME docs_citations
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check-citations.cmake)
