# SPDX-License-Identifier: GPL-2.0-or-later
# vservo.pc (<libdir>/pkgconfig): `pkg-config --cflags --libs vservo` is what a plain compiler
# command line needs. Our headers use OpenCV's and ViSP's types, so both are public dependencies:
# opencv4 through its own .pc; ViSP's libraries listed as its visp.pc lists them (-L, -l per
# library). apriltag and zlib are used inside the libraries only: private for a shared build, but
# public for a static one, since `pkg-config --libs` without --static leaves private ones out.
# Paths are relative to the .pc file itself (${pcfiledir}), so the installed tree can be moved.
set(pc_install_dir ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
file(RELATIVE_PATH pc_to_prefix /${pc_install_dir} /)
string(REGEX REPLACE "/$" "" pc_to_prefix "${pc_to_prefix}")

# Dependents before their dependencies: the modules in the reverse of the order they were defined.
get_property(pc_modules GLOBAL PROPERTY VSERVO_MODULES)
list(REVERSE pc_modules)
list(TRANSFORM pc_modules PREPEND -lvservo_ OUTPUT_VARIABLE pc_vservo_libs)
list(JOIN pc_vservo_libs " " pc_vservo_libs)

# ViSP's modules in the order of its own visp.pc (dependents first), as far as vservo uses them.
set(pc_visp_order visp_detection visp_imgproc visp_robot visp_gui visp_vision visp_io visp_vs visp_core)
set(pc_visp_libs "")
foreach(module IN LISTS pc_visp_order)
  if(NOT module IN_LIST VSERVO_VISP_COMPONENTS)
    continue()
  endif()
  string(REGEX REPLACE "^visp_" "" name ${module})
  list(APPEND pc_visp_libs -lvisp_${name})
endforeach()
foreach(module IN LISTS VSERVO_VISP_COMPONENTS)
  if(NOT module IN_LIST pc_visp_order)
    message(FATAL_ERROR "cmake/VservoPkgConfig.cmake: place ViSP's ${module} in pc_visp_order")
  endif()
endforeach()
get_target_property(visp_core_location visp_core LOCATION)
get_filename_component(visp_libdir "${visp_core_location}" DIRECTORY)
list(JOIN pc_visp_libs " " pc_visp_libs)

# ViSP's include directories less the compiler's own (opencv4's come with its .pc).
set(pc_cflags "")
foreach(dir IN LISTS VISP_INCLUDE_DIRS)
  if(NOT dir IN_LIST CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES AND NOT "-I${dir}" IN_LIST pc_cflags)
    list(APPEND pc_cflags -I${dir})
  endif()
endforeach()
list(JOIN pc_cflags " " pc_cflags)

# libapriltag-utils (the tag families' artwork, used by sim) has no .pc of its own.
if(BUILD_SHARED_LIBS)
  set(pc_requires "opencv4")
  set(pc_requires_private "apriltag zlib")
  set(pc_libs_private "-lapriltag-utils")
  set(pc_extra_libs "")
else()
  set(pc_requires "opencv4 apriltag zlib")
  set(pc_requires_private "")
  set(pc_libs_private "")
  set(pc_extra_libs " -lapriltag-utils")
endif()

set(pc_content "prefix=\${pcfiledir}/${pc_to_prefix}
libdir=\${prefix}/${CMAKE_INSTALL_LIBDIR}
includedir=\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}

Name: vservo
Description: ${PROJECT_DESCRIPTION}
Version: ${PROJECT_VERSION}
License: ${VSERVO_LICENSE}
Requires: ${pc_requires}
Requires.private: ${pc_requires_private}
Libs: -L\${libdir} ${pc_vservo_libs} -L${visp_libdir} ${pc_visp_libs}${pc_extra_libs}
Libs.private: ${pc_libs_private}
Cflags: -I\${includedir} ${pc_cflags}
")
string(REGEX REPLACE "\n[A-Za-z.]+: \n" "\n" pc_content "${pc_content}")  # the fields left empty
file(WRITE ${PROJECT_BINARY_DIR}/package/vservo.pc "${pc_content}")
install(FILES ${PROJECT_BINARY_DIR}/package/vservo.pc DESTINATION ${pc_install_dir})
