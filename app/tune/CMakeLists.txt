# The tuner's search (issue 21): CMA-ES through pagmo2 (Debian libpagmo-dev), for the CLI's
# `parkmap tune` and the studio. A library of its own: core links no optimisation framework.
find_package(pagmo REQUIRED)
add_library(parkmap_tune STATIC cmaes_search.cpp)
parkmap_library_options(parkmap_tune)
target_include_directories(parkmap_tune PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(parkmap_tune PUBLIC parkmap_core PRIVATE Pagmo::pagmo parkmap_warnings)
