# SPDX-License-Identifier: GPL-2.0-or-later
# vservo as an installed package: the version header, the exported module targets (vservo::<module>,
# each a component of find_package) and the umbrella vservo::vservo, vservoConfig.cmake and its
# version file under <libdir>/cmake/vservo, vservo.pc for pkg-config, the examples' sources, LICENSE.
include(CMakePackageConfigHelpers)

configure_file(${CMAKE_CURRENT_LIST_DIR}/Version.h.in ${PROJECT_BINARY_DIR}/include/vservo/Version.h @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/include/vservo/Version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vservo)

get_property(VSERVO_MODULE_NAMES GLOBAL PROPERTY VSERVO_MODULES)
list(TRANSFORM VSERVO_MODULE_NAMES PREPEND vservo_ OUTPUT_VARIABLE module_targets)
add_library(vservo_umbrella INTERFACE)
add_library(vservo::vservo ALIAS vservo_umbrella)
set_target_properties(vservo_umbrella PROPERTIES EXPORT_NAME vservo)
target_link_libraries(vservo_umbrella INTERFACE ${module_targets})

install(TARGETS vservo_thirdparty vservo_umbrella EXPORT vservoTargets)
install(EXPORT vservoTargets NAMESPACE vservo:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vservo)

set(VSERVO_INSTALL_SHARE_DIR ${CMAKE_INSTALL_DATADIR}/vservo)
set(config_dir ${PROJECT_BINARY_DIR}/package)
list(JOIN VSERVO_MODULE_NAMES " " VSERVO_COMPONENTS)
configure_file(${CMAKE_CURRENT_LIST_DIR}/vservoComponents.cmake.in ${config_dir}/vservoComponents.cmake @ONLY)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/vservoConfig.cmake.in ${config_dir}/vservoConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vservo
                              PATH_VARS CMAKE_INSTALL_INCLUDEDIR VSERVO_INSTALL_SHARE_DIR)
# 0.x: a minor release may change the API (semantic versioning's rule for major version zero),
# so only the same major.minor is compatible; from 1.0 on, SameMajorVersion.
write_basic_package_version_file(${config_dir}/vservoConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${config_dir}/vservoConfig.cmake ${config_dir}/vservoConfigVersion.cmake ${config_dir}/vservoComponents.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vservo)

# The package as the examples' find_package(vservo) sees it inside this build (examples/CMakeLists.txt):
# the targets exist already, so it checks the version and the components only.
set(VSERVO_IN_TREE_PACKAGE_DIR ${PROJECT_BINARY_DIR}/package-in-tree)
file(COPY ${config_dir}/vservoConfigVersion.cmake ${config_dir}/vservoComponents.cmake
     DESTINATION ${VSERVO_IN_TREE_PACKAGE_DIR})
file(WRITE ${VSERVO_IN_TREE_PACKAGE_DIR}/vservoConfig.cmake
     "# vservo's own build tree (cmake/VservoPackage.cmake): its targets are already defined.\n"
     "include(\${CMAKE_CURRENT_LIST_DIR}/vservoComponents.cmake)\n"
     "set(vservo_SHARE_DIR \"${VSERVO_BUILD_SHARE_DIR}\")\n")

include(${CMAKE_CURRENT_LIST_DIR}/VservoPkgConfig.cmake)
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})

# Each example folder builds against the installed package (examples/<name>/CMakeLists.txt); the
# in-tree list and tests (examples/CMakeLists.txt) stay behind.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/vservo/examples
        REGEX "examples/CMakeLists\\.txt$" EXCLUDE)
