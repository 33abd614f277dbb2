# Executables. The CLI and the device simulator link only core (and the CLI the tuner's search,
# app/tune); the studio needs Qt.
add_subdirectory(tune)
file(GLOB PARKMAP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(FILTER PARKMAP_CLI_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(parkmap_cli STATIC ${PARKMAP_CLI_SOURCES})
parkmap_library_options(parkmap_cli)
parkmap_precompile(parkmap_cli ${PARKMAP_CORE_PCH})
target_include_directories(parkmap_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(parkmap_cli PUBLIC parkmap_core parkmap_tune PRIVATE parkmap_warnings)

add_executable(parkmap cli/main.cpp)
target_link_libraries(parkmap PRIVATE parkmap_cli parkmap_warnings)
install(TARGETS parkmap RUNTIME DESTINATION bin)

add_subdirectory(lms_sim)
if(PARKMAP_BUILD_STUDIO)
  add_subdirectory(studio)
endif()
