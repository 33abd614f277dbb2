# Installation layout and the Debian package (included from the top-level CMakeLists.txt, so
# paths are relative to the project root). `cmake --install` puts:
#   bin/parkmap, bin/parkmap-studio, bin/parkmap-lms-sim          (app/*/CMakeLists.txt)
#   share/parkmap/demo.log.gz                                      (resources/CMakeLists.txt)
#   share/man/man1/parkmap.1.gz, parkmap-lms-sim.1.gz,
#                  parkmap-studio.1.gz                             (docs/man, gzip -9n)
#   share/applications/io.github.parkmap.studio.desktop            (with the studio)
#   share/metainfo/io.github.parkmap.studio.metainfo.xml           (AppStream, with the studio)
#   share/icons/hicolor/scalable/apps/io.github.parkmap.studio.svg (with the studio)
# `cpack` (or `cmake --build . --target package`) builds parkmap_<version>_amd64.deb with its
# Depends computed by dpkg-shlibdeps (package dpkg-dev).
include(GNUInstallDirs)

set(PARKMAP_APP_ID "io.github.parkmap.studio")
set(PARKMAP_MAINTAINER "parkmap maintainers <maintainers@users.noreply.parkmap.example>"
    CACHE STRING "Maintainer field of the Debian package")

# Man pages, compressed as Debian policy asks (gzip -9n: no name or time stamp, reproducible).
find_program(PARKMAP_GZIP gzip REQUIRED)
set(parkmap_man_pages parkmap parkmap-lms-sim)
if(PARKMAP_BUILD_STUDIO)
  list(APPEND parkmap_man_pages parkmap-studio)
endif()
set(parkmap_man_outputs)
foreach(page IN LISTS parkmap_man_pages)
  set(src ${PROJECT_SOURCE_DIR}/docs/man/${page}.1)
  set(out ${PROJECT_BINARY_DIR}/man/${page}.1.gz)
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/man
    COMMAND ${PARKMAP_GZIP} -9nc ${src} > ${out}
    DEPENDS ${src} VERBATIM)
  list(APPEND parkmap_man_outputs ${out})
endforeach()
add_custom_target(parkmap_man_pages ALL DEPENDS ${parkmap_man_outputs})
install(FILES ${parkmap_man_outputs} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

if(PARKMAP_BUILD_STUDIO)
  install(FILES ${PROJECT_SOURCE_DIR}/packaging/${PARKMAP_APP_ID}.desktop
          DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES ${PROJECT_SOURCE_DIR}/packaging/${PARKMAP_APP_ID}.metainfo.xml
          DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/parkmap.svg
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps
          RENAME ${PARKMAP_APP_ID}.svg)
endif()

# CPack: one Debian package with everything above.
set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGE_NAME "parkmap")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_VENDOR "parkmap")
set(CPACK_PACKAGE_CONTACT "${PARKMAP_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME "DEB-DEFAULT")  # parkmap_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${PARKMAP_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# CPack prepends the summary line and indents the body as Debian's Description field wants.
string(CONCAT CPACK_DEBIAN_PACKAGE_DESCRIPTION
       "parkmap finds parked vehicles in the scans of a 2D laser scanner (SICK LMS),\n"
       "uses them as landmarks in FastSLAM together with odometry and merges them\n"
       "into a map of vehicle poses (Tay, Pradalier, Laugier, FSR 2005).\n"
       "\n"
       "parkmap-studio shows and tunes the pipeline live from a log or a scanner;\n"
       "parkmap runs it in batch, simulates car parks and exports maps (JSON, CSV,\n"
       "SVG, PNG, GeoJSON).")
include(CPack)
