# The Debian package end to end (label "packaging"): cpack builds parkmap_<version>_amd64.deb,
# dpkg-deb unpacks it into a scratch root, and the installed parkmap runs on the installed demo
# log. Needs the whole project built first (ctest runs after the build).
add_test(NAME packaging.deb_install
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb_install_test.sh
                 ${PROJECT_BINARY_DIR} ${PROJECT_VERSION} $<BOOL:${PARKMAP_BUILD_STUDIO}>)
set_tests_properties(packaging.deb_install PROPERTIES LABELS packaging TIMEOUT 300)
