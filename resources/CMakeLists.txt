# The bundled demo log and default parameters are installed with the binaries.
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/demo.log.gz DESTINATION share/parkmap OPTIONAL)
