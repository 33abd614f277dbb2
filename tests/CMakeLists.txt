# Every *_test.cpp under tests/ is registered automatically. Tests are grouped into one
# executable per area (linking what that area needs); each TEST is its own ctest entry.
find_package(GTest REQUIRED)
include(GoogleTest)

function(parkmap_add_test_group name glob_dir)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${glob_dir}/*_test.cpp)
  if(NOT srcs)
    return()
  endif()
  file(GLOB_RECURSE helpers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${glob_dir}/*_helpers.cpp)
  add_executable(${name} ${srcs} ${helpers})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gmock GTest::gtest_main parkmap_warnings ${ARGN})
  target_compile_definitions(${name} PRIVATE
    PARKMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PARKMAP_BINARY_DIR="${PROJECT_BINARY_DIR}"
    PARKMAP_TEST_DATA_DIR="${PARKMAP_DATA_DIR}")
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 600)
endfunction()

parkmap_add_test_group(parkmap_core_tests core parkmap_core)
# The serial threads test runs the simulated scanner in-process (parkmap_lms_sim_lib).
parkmap_add_test_group(parkmap_cli_tests app/cli parkmap_cli parkmap_lms_sim_lib)
# The record tests drive the parkmap-lms-sim executable on a pseudo-terminal.
if(TARGET parkmap_cli_tests AND TARGET parkmap-lms-sim)
  add_dependencies(parkmap_cli_tests parkmap-lms-sim)
endif()
if(PARKMAP_BUILD_STUDIO)
  # GUI-side tests link every Qt library the project builds.
  set(gui_libs parkmap_widgets Qt6::Test)
  foreach(lib parkmap_app_qt parkmap_lms_sim_lib)
    if(TARGET ${lib})
      list(APPEND gui_libs ${lib})
    endif()
  endforeach()
  parkmap_add_test_group(parkmap_widgets_tests widgets ${gui_libs})
  parkmap_add_test_group(parkmap_app_tests app/studio ${gui_libs})
  # The studio live test drives the parkmap-lms-sim executable on a pseudo-terminal.
  if(TARGET parkmap_app_tests AND TARGET parkmap-lms-sim)
    add_dependencies(parkmap_app_tests parkmap-lms-sim)
  endif()
  parkmap_add_test_group(parkmap_serial_tests app/serial ${gui_libs})
endif()

add_subdirectory(bench)
add_subdirectory(packaging)
add_subdirectory(scripts)
