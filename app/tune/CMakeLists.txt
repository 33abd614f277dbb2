# The tuner's search (issue 21): CMA-ES over Eigen, for the CLI's `parkmap tune` and the
# studio's Tools > Tune.
add_library(parkmap_tune STATIC cmaes_search.cpp)
parkmap_library_options(parkmap_tune)
target_include_directories(parkmap_tune PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(parkmap_tune PUBLIC parkmap_core PRIVATE Eigen3::Eigen parkmap_warnings)
