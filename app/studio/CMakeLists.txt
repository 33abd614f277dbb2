# parkmap-studio: everything except main.cpp is the library parkmap_app_qt, so tests can use it.
file(GLOB PARKMAP_APP_QT_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
list(FILTER PARKMAP_APP_QT_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(parkmap_app_qt STATIC ${PARKMAP_APP_QT_SOURCES})
parkmap_precompile(parkmap_app_qt ${PARKMAP_CORE_PCH} ${PARKMAP_QT_PCH})
set_target_properties(parkmap_app_qt PROPERTIES AUTOMOC ON)
target_include_directories(parkmap_app_qt PUBLIC ${PROJECT_SOURCE_DIR})
# parkmap_tune: Tools > Tune runs the search of `parkmap tune` (CMA-ES, app/tune).
target_link_libraries(parkmap_app_qt PUBLIC parkmap_widgets parkmap_tune Qt6::SerialPort
                      Qt6::Network Qt6::Svg PRIVATE parkmap_warnings)
# The source tree's resources/ (bundled demo log) for runs from the build tree.
target_compile_definitions(parkmap_app_qt PRIVATE PARKMAP_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/resources")

add_executable(parkmap-studio main.cpp)
target_link_libraries(parkmap-studio PRIVATE parkmap_app_qt parkmap_warnings)
vtk_module_autoinit(TARGETS parkmap-studio MODULES ${VTK_LIBRARIES})
install(TARGETS parkmap-studio RUNTIME DESTINATION bin)
