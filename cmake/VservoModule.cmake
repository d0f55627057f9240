# SPDX-License-Identifier: GPL-2.0-or-later
# vservo_add_module(<name> LAYER <n> [DEPENDS <module>...] [PRIVATE_LIBRARIES <target>...]
#                   PUBLIC_HEADERS <header>...)
#
# One folder src/<name> is one library, vservo_<name> (alias vservo::<name>), made of every .cpp
# in the folder and its subfolders (one per detector in features). DEPENDS names the other vservo
# modules the folder may use: they are linked, and the module_includes test fails when a file of
# the folder includes a header of any other module. LAYER keeps the graph one way: a module may
# depend only on modules of a lower layer, so two modules of one layer never know each other.
# Headers are included as <vservo/<name>/X.h> (<vservo/<name>/<sub>/X.h>): in the build tree
# through a link include/vservo/<name> -> src/<name>, once installed from include/vservo/<name>/.
# PUBLIC_HEADERS (paths relative to the folder) are the only headers installed: the API, and every
# header it includes (the ctest package_headers compiles each installed header alone and compares
# the installed set with the list in docs/library.md). The other headers stay in the build tree.
# The library is static or, with BUILD_SHARED_LIBS, shared (symbols as cmake/vservo.map says), and
# joins the export set vservoTargets (cmake/VservoPackage.cmake), as vservo::<name>.
include(GNUInstallDirs)

function(vservo_add_module name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "LAYER" "DEPENDS;PRIVATE_LIBRARIES;PUBLIC_HEADERS")
  if(NOT ARG_LAYER MATCHES "^[0-9]+$")
    message(FATAL_ERROR "vservo module '${name}': give LAYER <n> (0 = depends on no other module)")
  endif()
  if(NOT ARG_PUBLIC_HEADERS)
    message(FATAL_ERROR "vservo module '${name}': give PUBLIC_HEADERS <header>... (the headers to install)")
  endif()
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  set(target vservo_${name})
  add_library(${target} ${sources})
  add_library(vservo::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  target_compile_features(${target} PUBLIC cxx_std_17)
  vservo_set_shared_library_properties(${target})

  file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/include/vservo)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/include/vservo/${name} SYMBOLIC)
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  foreach(header IN LISTS ARG_PUBLIC_HEADERS)
    if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${header})
      message(FATAL_ERROR "vservo module '${name}': PUBLIC_HEADERS names ${header}, which is not in ${CMAKE_CURRENT_SOURCE_DIR}")
    endif()
    get_filename_component(subfolder ${header} DIRECTORY)
    install(FILES ${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vservo/${name}/${subfolder})
  endforeach()
  install(TARGETS ${target} EXPORT vservoTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
                                                 LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

  set(dependencies vservo_thirdparty)
  foreach(module IN LISTS ARG_DEPENDS)
    if(NOT TARGET vservo_${module})
      message(FATAL_ERROR "vservo module '${name}' depends on '${module}', which is not defined (yet): "
                          "add_subdirectory(src/${module}) must come first")
    endif()
    get_property(layer GLOBAL PROPERTY VSERVO_MODULE_LAYER_${module})
    if(NOT layer LESS ARG_LAYER)
      message(FATAL_ERROR "vservo module '${name}' (layer ${ARG_LAYER}) depends on '${module}' (layer ${layer}): "
                          "a module may use only modules of a lower layer")
    endif()
    list(APPEND dependencies vservo_${module})
  endforeach()
  target_link_libraries(${target} PUBLIC ${dependencies})
  if(ARG_PRIVATE_LIBRARIES)
    target_link_libraries(${target} PRIVATE ${ARG_PRIVATE_LIBRARIES})
  endif()
  vservo_configure_target(${target})

  set_property(GLOBAL APPEND PROPERTY VSERVO_MODULES ${name})
  set_property(GLOBAL PROPERTY VSERVO_MODULE_DEPENDS_${name} "${ARG_DEPENDS}")
  set_property(GLOBAL PROPERTY VSERVO_MODULE_DIR_${name} "${CMAKE_CURRENT_SOURCE_DIR}")
  set_property(GLOBAL PROPERTY VSERVO_MODULE_LAYER_${name} "${ARG_LAYER}")
endfunction()

# A shared module exports the symbols of namespace vservo only (cmake/vservo.map), so that the
# ViSP, OpenCV and standard-library code instantiated inside it stays its own. A linker version
# script rather than -fvisibility=hidden with export macros: it needs no edit in any header.
# Installed, a module finds the others beside itself ($ORIGIN).
function(vservo_set_shared_library_properties target)
  if(NOT BUILD_SHARED_LIBS)
    return()
  endif()
  set(map ${PROJECT_SOURCE_DIR}/cmake/vservo.map)
  target_link_options(${target} PRIVATE "LINKER:--version-script=${map}")
  set_target_properties(${target} PROPERTIES LINK_DEPENDS ${map} INSTALL_RPATH "$ORIGIN"
                                             VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
endfunction()

# Writes the declared module graph (one line per module: "<name> <dir> <dependency>...") for
# cmake/CheckModuleIncludes.cmake.
function(vservo_write_module_rules file)
  get_property(modules GLOBAL PROPERTY VSERVO_MODULES)
  set(rules "")
  foreach(name IN LISTS modules)
    get_property(dependencies GLOBAL PROPERTY VSERVO_MODULE_DEPENDS_${name})
    get_property(dir GLOBAL PROPERTY VSERVO_MODULE_DIR_${name})
    list(JOIN dependencies " " dependencies)
    string(APPEND rules "${name} ${dir} ${dependencies}\n")
  endforeach()
  file(WRITE ${file} "${rules}")
endfunction()
