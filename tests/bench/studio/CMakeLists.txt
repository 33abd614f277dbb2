# Studio benchmark (issue 8): an executable run under Xvfb by scripts/bench, not part of ctest.
add_executable(parkmap_studio_bench studio_bench.cpp)
target_link_libraries(parkmap_studio_bench PRIVATE parkmap_app_qt parkmap_warnings)
vtk_module_autoinit(TARGETS parkmap_studio_bench MODULES ${VTK_LIBRARIES})
