# parkmap-lms-sim: a simulated SICK LMS 2xx on a pseudo-terminal. Everything but main.cpp is
# parkmap_lms_sim_lib so tests can run the device in-process. No Qt.
file(GLOB PARKMAP_LMS_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER PARKMAP_LMS_SIM_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(parkmap_lms_sim_lib STATIC ${PARKMAP_LMS_SIM_SOURCES})
parkmap_library_options(parkmap_lms_sim_lib)
target_include_directories(parkmap_lms_sim_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(parkmap_lms_sim_lib PUBLIC parkmap_cli parkmap_core util Threads::Threads
                      PRIVATE parkmap_warnings)

add_executable(parkmap-lms-sim main.cpp)
target_link_libraries(parkmap-lms-sim PRIVATE parkmap_lms_sim_lib parkmap_warnings)
install(TARGETS parkmap-lms-sim RUNTIME DESTINATION bin)
