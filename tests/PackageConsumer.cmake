# cmake -DBUILD_DIR=<vservo build> -DSOURCE_DIR=<vservo source> -DCONSUMER_DIR=<tests/consumer>
#       -DWORK_DIR=<scratch> -DGENERATOR=<generator> -DCXX_COMPILER=<c++> [-DCOMPILER_LAUNCHER=<ccache>]
#       -DBUILD_TYPE=<type> -P PackageConsumer.cmake
#
# Installs the built vservo into WORK_DIR/prefix (nothing is rebuilt), checks that no installed
# CMake file (and, without debug information, no installed binary) names the source or build
# tree or the prefix, checks that the installed vservo runs its installed plot scripts, then
# configures, builds and runs tests/consumer against that prefix.
cmake_minimum_required(VERSION 3.25)
foreach(variable BUILD_DIR SOURCE_DIR CONSUMER_DIR WORK_DIR GENERATOR CXX_COMPILER)
  if(NOT ${variable})
    message(FATAL_ERROR "PackageConsumer: give -D${variable}=...")
  endif()
endforeach()

function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "PackageConsumer: ${step} failed (${status}):\n${out}")
  endif()
  message(STATUS "${step}: ok")
  set(output "${out}" PARENT_SCOPE)
endfunction()

set(prefix ${WORK_DIR}/prefix)
set(consumer_build ${WORK_DIR}/consumer-build)
file(REMOVE_RECURSE ${WORK_DIR})

run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

# A relocatable package: paths relative to the installed files only.
set(checked ${prefix}/lib/cmake/vservo/*.cmake)
if(BUILD_TYPE MATCHES "^(Release|MinSizeRel)$")
  list(APPEND checked ${prefix}/bin/*)
endif()
file(GLOB checked_files ${checked})
foreach(path IN ITEMS ${SOURCE_DIR} ${BUILD_DIR} ${prefix})
  string(REGEX REPLACE "([][+.*()^$?|\\\\])" "\\\\\\1" path_regex "${path}")
  foreach(file IN LISTS checked_files)
    file(STRINGS ${file} hits REGEX "${path_regex}")
    if(hits)
      list(GET hits 0 hit)
      message(FATAL_ERROR "PackageConsumer: installed ${file} names ${path}: '${hit}'")
    endif()
  endforeach()
endforeach()
list(LENGTH checked_files count)
message(STATUS "no source, build or prefix path in ${count} installed files")

# The installed command finds its plot scripts in <prefix>/share/vservo/plot (not in a source or
# build tree: VSERVO_SHARE_DIR unset) and they draw: a missing or failing script is only a warning.
run("the installed vservo track" ${CMAKE_COMMAND} -E env --unset=VSERVO_SHARE_DIR ${prefix}/bin/vservo track
    --motion ${prefix}/share/vservo/motions/fast.txt --points 1 --dt 1 --out ${WORK_DIR}/track)
if(output MATCHES "warning: plot script")
  message(FATAL_ERROR "PackageConsumer: the installed vservo track did not plot:\n${output}")
endif()
foreach(plot IN ITEMS joints.png tool_pose.png error.png)
  if(NOT EXISTS ${WORK_DIR}/track/${plot})
    message(FATAL_ERROR "PackageConsumer: the installed vservo track wrote no ${plot}:\n${output}")
  endif()
endforeach()
message(STATUS "the installed vservo track drew joints.png, tool_pose.png and error.png")

set(launcher "")
if(COMPILER_LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${COMPILER_LAUNCHER})
endif()
run("configure the consumer" ${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${consumer_build} -G ${GENERATOR}
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX_COMPILER} ${launcher}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
# The package found must be the one just installed, not a build tree or another install.
file(STRINGS ${consumer_build}/CMakeCache.txt found REGEX "^vservo_DIR:")
if(NOT found STREQUAL "vservo_DIR:PATH=${prefix}/lib/cmake/vservo")
  message(FATAL_ERROR "PackageConsumer: the consumer found '${found}', not ${prefix}/lib/cmake/vservo")
endif()
run("build the consumer" ${CMAKE_COMMAND} --build ${consumer_build})
run("run the consumer" ${consumer_build}/vservo_consumer ${prefix}/share/vservo/config/color.yml)
message("${output}")
