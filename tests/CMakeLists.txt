# Every *_test.cpp under tests/ is registered automatically. Tests are grouped into one
# executable per area (linking what that area needs); each TEST is its own ctest entry.
find_package(GTest REQUIRED)
include(GoogleTest)

# PARKMAP_TEST_GROUPS (top-level CMakeLists.txt) chooses which of these executables a tree
# builds: scripts/test builds the GUI groups in the Release tree and core + cli in the ASan tree.
function(parkmap_add_test_group group name glob_dir)
  if(NOT group IN_LIST PARKMAP_TEST_GROUPS)
    return()
  endif()
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${glob_dir}/*_test.cpp)
  if(PARKMAP_TEST_ONLY_${group})
    list(FILTER srcs INCLUDE REGEX "${PARKMAP_TEST_ONLY_${group}}")
  endif()
  if(NOT srcs)
    return()
  endif()
  file(GLOB_RECURSE helpers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${glob_dir}/*_helpers.cpp)
  add_executable(${name} ${srcs} ${helpers})
  parkmap_precompile(${name} ${PARKMAP_TEST_PCH})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gmock GTest::gtest_main parkmap_warnings ${ARGN})
  target_compile_definitions(${name} PRIVATE
    PARKMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PARKMAP_BINARY_DIR="${PROJECT_BINARY_DIR}"
    PARKMAP_TEST_DATA_DIR="${PARKMAP_DATA_DIR}")
  # A GTEST_SKIP (a missing display or real log) is reported by ctest as skipped, not passed.
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 600 SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endfunction()

# What every test translation unit includes; precompiled once per executable (PARKMAP_PCH).
set(PARKMAP_TEST_PCH ${PARKMAP_CORE_PCH} <gtest/gtest.h> <gmock/gmock.h>)

parkmap_add_test_group(core parkmap_core_tests core parkmap_core)
# The serial threads test runs the simulated scanner in-process (parkmap_lms_sim_lib).
parkmap_add_test_group(cli parkmap_cli_tests app/cli parkmap_cli parkmap_lms_sim_lib)
# The tuner's search (app/tune: CMA-ES) on known functions.
parkmap_add_test_group(cli parkmap_tune_tests app/tune parkmap_tune)
# The core tests that mean something only uninstrumented (a bounded-memory check: the
# sanitizers' allocators keep freed memory), for a tree without the core group (scripts/test's
# Release tree).
if(NOT "core" IN_LIST PARKMAP_TEST_GROUPS)
  set(PARKMAP_TEST_ONLY_plain "/core/io/bad_input_test\\.cpp$")
  parkmap_add_test_group(plain parkmap_plain_tests core parkmap_core)
endif()
# The threaded CLI tests alone (the TSan tree: scripts/test-sanitizers tsan).
set(PARKMAP_TEST_ONLY_threads "/(record|serial_threads)_test\\.cpp$")
parkmap_add_test_group(threads parkmap_thread_tests app/cli parkmap_cli parkmap_lms_sim_lib)
# ... and the core's: the pose graph solved on a background thread (OnlineRefiner).
set(PARKMAP_TEST_ONLY_threads "/core/pipeline/online_refiner_test\\.cpp$")
parkmap_add_test_group(threads parkmap_core_thread_tests core parkmap_core)
# The record tests drive the parkmap-lms-sim executable on a pseudo-terminal.
foreach(t parkmap_cli_tests parkmap_thread_tests)
  if(TARGET ${t} AND TARGET parkmap-lms-sim)
    add_dependencies(${t} parkmap-lms-sim)
  endif()
endforeach()
if(PARKMAP_BUILD_STUDIO)
  # GUI-side tests link every Qt library the project builds.
  set(gui_libs parkmap_widgets Qt6::Test)
  foreach(lib parkmap_app_qt parkmap_lms_sim_lib)
    if(TARGET ${lib})
      list(APPEND gui_libs ${lib})
    endif()
  endforeach()
  set(PARKMAP_TEST_PCH ${PARKMAP_TEST_PCH} ${PARKMAP_QT_PCH})
  parkmap_add_test_group(widgets parkmap_widgets_tests widgets ${gui_libs})
  parkmap_add_test_group(app parkmap_app_tests app/studio ${gui_libs})
  # The studio live test drives the parkmap-lms-sim executable on a pseudo-terminal; the truth
  # test compares with the parkmap executable's eval-detect.
  if(TARGET parkmap_app_tests AND TARGET parkmap-lms-sim)
    add_dependencies(parkmap_app_tests parkmap-lms-sim)
  endif()
  if(TARGET parkmap_app_tests AND TARGET parkmap)
    add_dependencies(parkmap_app_tests parkmap)
  endif()
  parkmap_add_test_group(serial parkmap_serial_tests app/serial ${gui_libs})
endif()

add_subdirectory(bench)
add_subdirectory(packaging)
add_subdirectory(scripts)
