# vservo as an installed CMake package: the version header, the exported module targets
# (vservo::<module>), vservoConfig.cmake and its version file under <prefix>/lib/cmake/vservo,
# and the command-line executables.
include(CMakePackageConfigHelpers)

configure_file(${CMAKE_CURRENT_LIST_DIR}/Version.h.in ${PROJECT_BINARY_DIR}/include/vservo/Version.h @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/include/vservo/Version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vservo)

install(TARGETS vservo_thirdparty EXPORT vservoTargets)
install(EXPORT vservoTargets NAMESPACE vservo:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vservo)

set(VSERVO_INSTALL_SHARE_DIR ${CMAKE_INSTALL_DATADIR}/vservo)
set(config_dir ${PROJECT_BINARY_DIR}/package)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/vservoConfig.cmake.in ${config_dir}/vservoConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vservo
                              PATH_VARS CMAKE_INSTALL_INCLUDEDIR VSERVO_INSTALL_SHARE_DIR)
# 0.x: a minor release may change the API (semantic versioning's rule for major version zero),
# so only the same major.minor is compatible; from 1.0 on, SameMajorVersion.
write_basic_package_version_file(${config_dir}/vservoConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${config_dir}/vservoConfig.cmake ${config_dir}/vservoConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vservo)
