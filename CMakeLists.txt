cmake_minimum_required(VERSION 3.25)
project(parkmap VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Car park maps from a 2D laser scanner: vehicle detection + FastSLAM")

option(PARKMAP_BUILD_STUDIO "Build the Qt 6 / VTK studio and widgets" ON)
option(PARKMAP_BUILD_TESTS "Build the GoogleTest suite and benchmarks" ON)
option(PARKMAP_WERROR "Treat warnings as errors" OFF)
option(PARKMAP_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (clang; scripts/fuzz)" OFF)
option(PARKMAP_PCH "Precompile the heavy third-party headers (Eigen, OpenCV, JSON, GoogleTest, Qt)" ON)
# Which test executables to build (tests/CMakeLists.txt): core, cli, widgets, app, serial;
# threads (the threaded CLI tests alone, for the TSan tree) and plain (the core tests that need
# an uninstrumented build, where core is not built). scripts/test splits them between its
# Release and ASan trees so that no test is compiled twice.
set(PARKMAP_TEST_GROUPS "core;cli;widgets;app;serial" CACHE STRING "Test executables to build")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Optional: reuse compilations across build trees when ccache is installed (not required).
find_program(PARKMAP_CCACHE ccache)
if(PARKMAP_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${PARKMAP_CCACHE})
  set(CMAKE_C_COMPILER_LAUNCHER ${PARKMAP_CCACHE})
endif()
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Warnings apply to our targets only (third-party headers are SYSTEM includes).
add_library(parkmap_warnings INTERFACE)
target_compile_options(parkmap_warnings INTERFACE -Wall -Wextra -Wpedantic)
# GCC 12 reports false -Wrestrict/-Wstringop-overflow in libstdc++'s std::string operator+ at -O3
# (GCC bug 105329), and with precompiled headers also a false -Warray-bounds in
# std::string::insert's memcpy (the same family: GCC bugs 105651, 107852; 12 files of core at
# -O3); they are not about our code, and ASan checks the bounds at run time.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(parkmap_warnings INTERFACE -Wno-restrict -Wno-stringop-overflow)
  if(PARKMAP_PCH)
    target_compile_options(parkmap_warnings INTERFACE -Wno-array-bounds)
  endif()
endif()
if(PARKMAP_WERROR)
  target_compile_options(parkmap_warnings INTERFACE -Werror)
endif()

# Precompiled headers (issue 23, docs/ci-time.md): the third-party headers that most of a
# target's translation units include, parsed once per target instead of once per file. Only
# system headers go in, so a file still has to include what it uses to build with PARKMAP_PCH
# off (CMAKE_DISABLE_PRECOMPILE_HEADERS does the same).
set(PARKMAP_CORE_PCH <algorithm> <cmath> <memory> <optional> <string> <vector> <Eigen/Core>
    <Eigen/Dense> <nlohmann/json.hpp> <opencv2/core.hpp>)
set(PARKMAP_QT_PCH <QObject> <QString> <QWidget> <QImage> <QPainter> <QTimer> <QLabel>
    <QHBoxLayout> <QVBoxLayout>)
# Extra compile options of the libraries (core, CLI, device simulator), after CMAKE_CXX_FLAGS so
# that they win: the sanitizer trees build their tests at -Og (fast to compile) and the
# libraries, where the tests spend their time, at -O1 (scripts/test-sanitizers).
set(PARKMAP_LIB_OPTIONS "" CACHE STRING "Extra compile options of the parkmap libraries")
function(parkmap_library_options target)
  if(PARKMAP_LIB_OPTIONS)
    target_compile_options(${target} PRIVATE ${PARKMAP_LIB_OPTIONS})
  endif()
endfunction()
function(parkmap_precompile target)
  if(PARKMAP_PCH)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()

# Tests and benchmarks find the third-party logs at ../shared/data next to the project root.
set(PARKMAP_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "Shared real-data logs")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(nlohmann_json 3 REQUIRED)
# The pose graph (core/graph): Debian libceres-dev.
find_package(Ceres 2 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
# WGS84 <-> local frame of the GeoJSON export (core/geometry/geodetic.cpp): Debian
# libgeographiclib-dev. Its FindGeographicLib.cmake sets no target; its pkg-config file does.
pkg_check_modules(GEOGRAPHICLIB REQUIRED IMPORTED_TARGET geographiclib)
find_package(Threads REQUIRED)

add_subdirectory(core)
if(PARKMAP_BUILD_STUDIO)
  find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets SerialPort Network Svg Test)
  # VTK's CMake config needs MPI's C target to exist (PLATFORM.md).
  find_package(MPI COMPONENTS C)
  find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel CommonColor FiltersSources
               FiltersGeneral RenderingCore RenderingOpenGL2 RenderingFreeType
               RenderingAnnotation InteractionStyle)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)
add_subdirectory(resources)

if(PARKMAP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(PARKMAP_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

include(packaging/CMakeLists.txt OPTIONAL)
