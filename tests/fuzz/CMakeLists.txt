# libFuzzer targets (clang only), built by scripts/fuzz in build-fuzz/ with
# -DPARKMAP_BUILD_FUZZERS=ON and the whole tree compiled with
# -fsanitize=fuzzer-no-link,address,undefined. One executable fuzz_<target> per *_fuzz.cpp.
# They link only the parts of core the parsers are made of (io, sensor, geometry, scan), so
# the fuzz build does not wait for (or depend on clang accepting) the algorithm modules.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "PARKMAP_BUILD_FUZZERS needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
file(GLOB PARKMAP_FUZZ_CORE_SOURCES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/core/io/*.cpp ${PROJECT_SOURCE_DIR}/core/sensor/*.cpp
     ${PROJECT_SOURCE_DIR}/core/geometry/*.cpp ${PROJECT_SOURCE_DIR}/core/scan/*.cpp)
add_library(parkmap_fuzz_core STATIC ${PARKMAP_FUZZ_CORE_SOURCES})
target_include_directories(parkmap_fuzz_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(parkmap_fuzz_core
  PUBLIC Eigen3::Eigen opencv_core opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json
         ZLIB::ZLIB PkgConfig::LIBZIP
  PRIVATE parkmap_warnings)
target_compile_definitions(parkmap_fuzz_core PUBLIC PARKMAP_VERSION="${PROJECT_VERSION}")

file(GLOB PARKMAP_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
foreach(src ${PARKMAP_FUZZ_SOURCES})
  get_filename_component(target ${src} NAME_WE)
  string(REGEX REPLACE "_fuzz$" "" target ${target})
  add_executable(fuzz_${target} ${src})
  target_link_libraries(fuzz_${target} PRIVATE parkmap_fuzz_core parkmap_warnings)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
