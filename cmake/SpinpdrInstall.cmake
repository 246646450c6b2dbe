# The installed package: `cmake --install` puts the modules (their install rules are in
# spinpdr_add_module), the executable and this CMake package in place, so that another project
# can find_package(spinpdr) and link spinpdr::<module>.
include(CMakePackageConfigHelpers)

set(SPINPDR_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/spinpdr)

# render links OpenCV through this interface target, so it has to be exported with the
# modules; where it was built from the files Debian ships (no OpenCV package file), it
# carries their absolute paths.
set_target_properties(spinpdr_opencv PROPERTIES EXPORT_NAME opencv)
install(TARGETS spinpdr_opencv EXPORT spinpdrTargets)
set(SPINPDR_OPENCV_PACKAGE ${OpenCV_FOUND})

install(EXPORT spinpdrTargets NAMESPACE spinpdr:: DESTINATION ${SPINPDR_INSTALL_CMAKEDIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/spinpdrConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/spinpdrConfig.cmake
                              INSTALL_DESTINATION ${SPINPDR_INSTALL_CMAKEDIR})
# While the version is 0.x this accepts any 0.y, although a minor version may still change the
# interface before 1.0.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/spinpdrConfigVersion.cmake
                                 COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/spinpdrConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/spinpdrConfigVersion.cmake
        DESTINATION ${SPINPDR_INSTALL_CMAKEDIR})
