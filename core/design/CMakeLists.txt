# SPDX-License-Identifier: GPL-3.0-or-later
# dextra::design: the mechanism and its numbers. Geometry and the exact tendon roll-out, the
# paper's solver, the start-angle sweep, design optimisation, comparison, the servo step
# mapping, the design file and the exports. No bus, no network.
add_library(dextra_design STATIC
    include/dextra/design/geometry.h src/geometry.cpp
    include/dextra/design/design.h src/design.cpp
    include/dextra/design/stroke.h src/stroke.cpp
    include/dextra/design/papersolver.h src/papersolver.cpp
    include/dextra/design/sweep.h src/sweep.cpp
    include/dextra/design/analyticoptimum.h src/analyticoptimum.cpp
    include/dextra/design/designoptimizer.h src/designoptimizer.cpp
    include/dextra/design/pareto.h src/pareto.cpp
    include/dextra/design/compare.h src/compare.cpp
    include/dextra/design/fingerload.h src/fingerload.cpp
    include/dextra/design/servolibrary.h src/servolibrary.cpp
    include/dextra/design/loadprediction.h src/loadprediction.cpp
    include/dextra/design/designfile.h src/designfile.cpp
    include/dextra/design/exports.h src/exports.cpp
    include/dextra/design/operatingpoint.h src/operatingpoint.cpp
    include/dextra/design/provenance.h src/provenance.cpp
    include/dextra/design/tolerance.h src/tolerance.cpp
    include/dextra/design/designmap.h src/designmap.cpp
)
add_library(dextra::design ALIAS dextra_design)
target_include_directories(dextra_design PUBLIC include)
target_link_libraries(dextra_design
    PUBLIC dextra::common dextra::formats Qt6::Core Eigen3::Eigen dextra_options
    PRIVATE NLopt::nlopt_cxx)
dextra_domain(dextra_design core/design)
