# libparkmap_core: the whole method. Standard library, Eigen, OpenCV and Ceres only (no Qt, no VTK),
# plus GeographicLib behind core/geometry/geodetic.cpp (the ellipsoid maths of the GeoJSON export).
file(GLOB_RECURSE PARKMAP_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(parkmap_core STATIC ${PARKMAP_CORE_SOURCES})
parkmap_library_options(parkmap_core)
parkmap_precompile(parkmap_core ${PARKMAP_CORE_PCH})
target_include_directories(parkmap_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(parkmap_core
  PUBLIC Eigen3::Eigen opencv_core opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json
  PRIVATE parkmap_warnings Ceres::ceres ZLIB::ZLIB PkgConfig::LIBZIP PkgConfig::GEOGRAPHICLIB)
target_compile_definitions(parkmap_core PUBLIC PARKMAP_VERSION="${PROJECT_VERSION}")
set_target_properties(parkmap_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
