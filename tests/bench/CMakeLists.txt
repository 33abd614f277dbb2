# Google Benchmark suite (not part of ctest; scripts/bench runs it).
find_package(benchmark REQUIRED)
file(GLOB PARKMAP_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
if(PARKMAP_BENCH_SOURCES)
  add_executable(parkmap_bench ${PARKMAP_BENCH_SOURCES})
  parkmap_precompile(parkmap_bench ${PARKMAP_CORE_PCH} <benchmark/benchmark.h>)
  target_include_directories(parkmap_bench PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(parkmap_bench PRIVATE parkmap_core parkmap_tune benchmark::benchmark benchmark::benchmark_main parkmap_warnings)
  target_compile_definitions(parkmap_bench PRIVATE PARKMAP_TEST_DATA_DIR="${PARKMAP_DATA_DIR}"
                             PARKMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
if(PARKMAP_BUILD_STUDIO)
  add_subdirectory(studio)
endif()
