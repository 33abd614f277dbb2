# libparkmap_widgets: Qt 6 widgets (VTK host, scene layers, histogram view, parameter panel,
# playback bar). Depends on core; never on app/.
file(GLOB_RECURSE PARKMAP_WIDGETS_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(parkmap_widgets STATIC ${PARKMAP_WIDGETS_SOURCES})
parkmap_precompile(parkmap_widgets ${PARKMAP_CORE_PCH} ${PARKMAP_QT_PCH})
set_target_properties(parkmap_widgets PROPERTIES AUTOMOC ON)
target_include_directories(parkmap_widgets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(parkmap_widgets
  PUBLIC parkmap_core Qt6::Core Qt6::Gui Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets ${VTK_LIBRARIES}
  PRIVATE parkmap_warnings)
vtk_module_autoinit(TARGETS parkmap_widgets MODULES ${VTK_LIBRARIES})
