# SPDX-License-Identifier: GPL-2.0-or-later
# cmake -DPART=<consumer|headers|shared> -DBUILD_DIR=<vservo build> -DSOURCE_DIR=<vservo source>
#       -DCONSUMER_DIR=<tests/consumer> -DWORK_DIR=<scratch> -DGENERATOR=<generator> -DCXX_COMPILER=<c++>
#       [-DCOMPILER_LAUNCHER=<ccache>] -DBUILD_TYPE=<type> [-DPKG_CONFIG=<pkg-config>] [-DJOBS=<n>]
#       [-DBUILD_IS_SHARED=ON] [-DEXAMPLE_RUNS=<build>/examples/installed_example_runs.txt] [-DPYTHON=<python3, when the Python package is built>]
#       -P PackageConsumer.cmake
#
# vservo installed and used the way a user would:
#   consumer installs the built vservo into WORK_DIR/prefix (nothing is rebuilt), checks that no
#            installed CMake or pkg-config file (and, without debug information, no installed
#            binary) names the source or build tree or the prefix, that the installed vservo
#            runs its installed plot scripts and `vservo servo --marker color --motion fast --out D`
#            from a folder outside the source tree; then, against that prefix: tests/consumer (find_package with COMPONENTS, vservo::features, vservo::vservo), a
#            project asking for an unknown component (must fail naming it and the valid ones), a
#            plain compiler command line with `pkg-config --cflags --libs vservo`, and every
#            installed example (its own CMakeLists.txt) configured, built and run; and, when it is
#            built, the Python package imported from the prefix alone.
#   headers  installs likewise; the installed headers must be exactly the public set listed in
#            docs/library.md (and Version.h), and each must compile alone (one .cpp per header).
#   shared   installs a shared build of vservo: BUILD_DIR itself when it was configured with
#            BUILD_SHARED_LIBS=ON (-DBUILD_IS_SHARED=ON; `make test` builds so), otherwise one
#            configured anew with BUILD_SHARED_LIBS=ON, the libraries only (no commands, tests,
#            benchmarks or examples); checks that only shared libraries exporting namespace vservo
#            were installed, then builds and runs tests/consumer and the pkg-config program against them.
cmake_minimum_required(VERSION 3.22)
include(${CMAKE_CURRENT_LIST_DIR}/RequireArguments.cmake)
require_arguments(PART SOURCE_DIR CONSUMER_DIR WORK_DIR GENERATOR CXX_COMPILER BUILD_TYPE)
if(NOT PART MATCHES "^(consumer|headers|shared)$")
  message(FATAL_ERROR "PackageConsumer: PART is consumer, headers or shared, not '${PART}'")
endif()
if(NOT PART STREQUAL "shared" OR BUILD_IS_SHARED)
  require_arguments(BUILD_DIR)
endif()
if(NOT JOBS)
  set(JOBS 1)
endif()

function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "PackageConsumer: ${step} failed (${status}):\n${out}")
  endif()
  message(STATUS "${step}: ok")
  set(output "${out}" PARENT_SCOPE)
endfunction()

set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${prefix} ${WORK_DIR}/projects ${WORK_DIR}/track)
set(launcher "")
if(COMPILER_LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${COMPILER_LAUNCHER})
endif()
set(project_options -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX_COMPILER} ${launcher}
                    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)

# Configures and builds the project in `source` against the prefix (into WORK_DIR/projects/<name>),
# and checks that it found the package just installed, not a build tree or another install.
function(build_project name source)
  set(build ${WORK_DIR}/projects/${name})
  run("configure ${name}" ${CMAKE_COMMAND} -S ${source} -B ${build} ${project_options})
  file(STRINGS ${build}/CMakeCache.txt found REGEX "^vservo_DIR:")
  if(NOT found STREQUAL "vservo_DIR:PATH=${prefix}/lib/cmake/vservo")
    message(FATAL_ERROR "PackageConsumer: ${name} found '${found}', not ${prefix}/lib/cmake/vservo")
  endif()
  run("build ${name}" ${CMAKE_COMMAND} --build ${build} --parallel ${JOBS})
endfunction()

# tests/consumer built against the prefix; both its programs run.
function(build_and_run_consumer)
  build_project(consumer ${CONSUMER_DIR})
  run("run the consumer" ${WORK_DIR}/projects/consumer/vservo_consumer ${prefix}/share/vservo/config/color.yml)
  message("${output}")
  run("run the umbrella consumer" ${WORK_DIR}/projects/consumer/vservo_umbrella_consumer)
endfunction()

# tests/consumer/main.cpp built by a plain compiler command line with pkg-config's flags.
function(build_with_pkg_config)
  if(NOT PKG_CONFIG)
    message(FATAL_ERROR "PackageConsumer: give -DPKG_CONFIG=<pkg-config> (Debian: pkg-config)")
  endif()
  set(ENV{PKG_CONFIG_PATH} ${prefix}/lib/pkgconfig)
  run("pkg-config --cflags --libs vservo" ${PKG_CONFIG} --cflags --libs vservo)
  string(STRIP "${output}" flags)
  message(STATUS "pkg-config: ${flags}")
  separate_arguments(flags UNIX_COMMAND "${flags}")
  set(program ${WORK_DIR}/projects/pkg-config/vservo_consumer)
  file(MAKE_DIRECTORY ${WORK_DIR}/projects/pkg-config)
  run("c++ main.cpp $(pkg-config --cflags --libs vservo)"
      ${COMPILER_LAUNCHER} ${CXX_COMPILER} -O2 ${CONSUMER_DIR}/main.cpp -o ${program} ${flags})
  # The command line sets no run path: shared libraries in a prefix of one's own are found by LD_LIBRARY_PATH.
  run("run the pkg-config program" ${CMAKE_COMMAND} -E env LD_LIBRARY_PATH=${prefix}/lib
      ${program} ${prefix}/share/vservo/config/color.yml)
endfunction()

if(PART STREQUAL "shared")
  if(BUILD_IS_SHARED)
    set(vservo_build ${BUILD_DIR})
  else()
    set(vservo_build ${WORK_DIR}/vservo-build)
    # Debug: unoptimised code compiles faster, and the libraries' optimisation is not what this
    # checks; nor are warnings (the main build's -Werror is), which -O0 reports differently.
    run("configure vservo with BUILD_SHARED_LIBS=ON" ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${vservo_build}
        -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_COMPILER=${CXX_COMPILER} ${launcher}
        -DVSERVO_WERROR=OFF -DBUILD_SHARED_LIBS=ON -DVSERVO_APPS=OFF -DVSERVO_TESTS=OFF -DVSERVO_BENCHMARKS=OFF -DVSERVO_EXAMPLES=OFF)
    run("build the shared libraries" ${CMAKE_COMMAND} --build ${vservo_build} --parallel ${JOBS})
  endif()
  run("cmake --install (shared)" ${CMAKE_COMMAND} --install ${vservo_build} --prefix ${prefix})
  file(GLOB shared_libraries ${prefix}/lib/libvservo_*.so)
  file(GLOB static_libraries ${prefix}/lib/libvservo_*.a)
  list(LENGTH shared_libraries count)
  if(count EQUAL 0 OR static_libraries)
    message(FATAL_ERROR "PackageConsumer: the shared build installed '${shared_libraries}' and '${static_libraries}'")
  endif()
  message(STATUS "${count} shared libraries installed")
  # Exported: namespace vservo only (cmake/vservo.map), with its vtables, type information etc.
  find_program(NM nm REQUIRED)
  foreach(library IN LISTS shared_libraries)
    run("nm ${library}" ${NM} --dynamic --defined-only --demangle ${library})
    string(REGEX REPLACE "\n$" "" symbols "${output}")
    string(REPLACE ";" "," symbols "${symbols}")
    string(REPLACE "\n" ";" symbols "${symbols}")
    list(FILTER symbols EXCLUDE REGEX "^[0-9a-f]+ [A-Za-z] (typeinfo for |typeinfo name for |vtable for |VTT for |(non-)?virtual thunk to |guard variable for )?vservo::")
    if(symbols)
      list(GET symbols 0 symbol)
      message(FATAL_ERROR "PackageConsumer: ${library} exports a symbol outside namespace vservo: '${symbol}'")
    endif()
  endforeach()
  message(STATUS "the shared libraries export namespace vservo only")
  build_and_run_consumer()
  build_with_pkg_config()
  return()
endif()

run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

if(PART STREQUAL "headers")
  # The documented set: in docs/library.md, lines "- **<module>**: `A.h`, `sub/B.h`, ...".
  file(STRINGS ${SOURCE_DIR}/docs/library.md lines REGEX "^- \\*\\*[a-z]+\\*\\*: `")
  set(documented vservo/Version.h)
  foreach(line IN LISTS lines)
    string(REGEX MATCH "^- \\*\\*([a-z]+)\\*\\*: (.*)$" _ "${line}")
    set(module ${CMAKE_MATCH_1})
    string(REGEX MATCHALL "`[^`]+`" names "${CMAKE_MATCH_2}")
    foreach(name IN LISTS names)
      string(REPLACE "`" "" name "${name}")
      list(APPEND documented vservo/${module}/${name})
    endforeach()
  endforeach()
  file(GLOB_RECURSE installed RELATIVE ${prefix}/include ${prefix}/include/*)
  set(undocumented ${installed})
  list(REMOVE_ITEM undocumented ${documented})
  set(missing ${documented})
  list(REMOVE_ITEM missing ${installed})
  if(undocumented OR missing)
    message(FATAL_ERROR "PackageConsumer: installed but not in docs/library.md's public headers: '${undocumented}'; "
                        "listed there but not installed: '${missing}'")
  endif()
  list(LENGTH installed count)
  message(STATUS "the ${count} installed headers are the documented public set")

  set(project_dir ${WORK_DIR}/projects/headers-source)
  set(sources "")
  foreach(header IN LISTS installed)
    string(MAKE_C_IDENTIFIER ${header} stem)
    file(WRITE ${project_dir}/${stem}.cpp "#include <${header}>\n")
    list(APPEND sources ${stem}.cpp)
  endforeach()
  list(JOIN sources " " sources)
  file(WRITE ${project_dir}/CMakeLists.txt "cmake_minimum_required(VERSION 3.22)
project(vservo_headers LANGUAGES CXX)
find_package(vservo 0.2 REQUIRED)
add_library(headers OBJECT ${sources})
target_link_libraries(headers PRIVATE vservo::vservo)
")
  build_project(headers ${project_dir})
  message(STATUS "each of the ${count} installed headers compiles alone")
  return()
endif()

# A relocatable package: paths relative to the installed files only.
set(checked ${prefix}/lib/cmake/vservo/*.cmake ${prefix}/lib/pkgconfig/vservo.pc)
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
# build tree: VSERVO_SHARE_DIR unset) and they draw: a missing or failing script fails the command.
run("the installed vservo track" ${CMAKE_COMMAND} -E env --unset=VSERVO_SHARE_DIR ${prefix}/bin/vservo track
    --motion ${prefix}/share/vservo/motions/fast.txt --points 1 --dt 1 --out ${WORK_DIR}/track)
if(output MATCHES "plot script")
  message(FATAL_ERROR "PackageConsumer: the installed vservo track did not plot:\n${output}")
endif()
foreach(plot IN ITEMS joints.png tool_pose.png error.png)
  if(NOT EXISTS ${WORK_DIR}/track/${plot})
    message(FATAL_ERROR "PackageConsumer: the installed vservo track wrote no ${plot}:\n${output}")
  endif()
endforeach()
message(STATUS "the installed vservo track drew joints.png, tool_pose.png and error.png")

# As a user would run it: from a folder of one's own outside the source tree, the shipped motion
# by its name, which the installed vservo resolves in its own <prefix>/share/vservo.
run("the installed vservo --data-dir" ${CMAKE_COMMAND} -E env --unset=VSERVO_SHARE_DIR ${prefix}/bin/vservo --data-dir)
string(STRIP "${output}" data_dir)
if(NOT data_dir STREQUAL "${prefix}/share/vservo")
  message(FATAL_ERROR "PackageConsumer: the installed vservo --data-dir is '${data_dir}', not ${prefix}/share/vservo")
endif()
set(user_dir ${WORK_DIR}/user)
string(FIND "${user_dir}/" "${SOURCE_DIR}/" inside)
if(inside EQUAL 0)
  string(RANDOM LENGTH 10 suffix)
  set(user_dir /tmp/vservo-package-user-${suffix})
endif()
file(REMOVE_RECURSE ${user_dir})
file(MAKE_DIRECTORY ${user_dir})
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=VSERVO_SHARE_DIR ${prefix}/bin/vservo servo --marker color
                        --motion fast --out D
                WORKING_DIRECTORY ${user_dir} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE out)
foreach(file IN ITEMS steps.csv summary.csv limits.csv targets.csv error.png)
  if(NOT EXISTS ${user_dir}/D/${file})
    set(status "no D/${file}")
  endif()
endforeach()
file(REMOVE_RECURSE ${user_dir})
if(NOT status EQUAL 0)
  message(FATAL_ERROR "PackageConsumer: `vservo servo --marker color --motion fast --out D` from the prefix, in "
                      "${user_dir}: ${status}\n${out}")
endif()
message(STATUS "the installed vservo servo --marker color --motion fast --out D ran outside the source tree")

# The installed Python package imports from the prefix alone and finds the installed data.
set(python_package ${prefix}/lib/python3/dist-packages)
if(EXISTS ${python_package}/vservo AND PYTHON)
  # In a file: run() passes its arguments on as a list, which would split the code at each ';'.
  file(WRITE ${WORK_DIR}/import_vservo.py "import numpy\nimport vservo\n"
       "face_on = numpy.array([[1, 0, 0, 0], [0, -1, 0, 0], [0, 0, -1, 0.5], [0, 0, 0, 1.0]])\n"
       "assert vservo.detect(vservo.render('color', face_on), config='color').found\n"
       "print(vservo.__file__)\n")
  run("the installed Python package" ${CMAKE_COMMAND} -E env --unset=VSERVO_SHARE_DIR PYTHONPATH=${python_package}
      ${PYTHON} ${WORK_DIR}/import_vservo.py)
  if(NOT output MATCHES "^${python_package}/vservo/__init__.py")
    message(FATAL_ERROR "PackageConsumer: python imported vservo from elsewhere:\n${output}")
  endif()
  message(STATUS "the installed Python package imports from the prefix and detects with a shipped config")
endif()

build_and_run_consumer()

# An unknown component: the package is not found, and the message names it and the valid ones.
set(unknown_dir ${WORK_DIR}/projects/unknown-component-source)
file(WRITE ${unknown_dir}/CMakeLists.txt "cmake_minimum_required(VERSION 3.22)
project(vservo_unknown_component LANGUAGES CXX)
find_package(vservo 0.2 REQUIRED COMPONENTS features nonsense)
")
execute_process(COMMAND ${CMAKE_COMMAND} -S ${unknown_dir} -B ${WORK_DIR}/projects/unknown-component ${project_options}
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE out)
string(REGEX REPLACE "[ \t\r\n]+" " " out_line "${out}")
file(STRINGS ${BUILD_DIR}/module_rules.txt rules)
list(TRANSFORM rules REPLACE " .*" "")
list(JOIN rules ", " modules)
set(expected "vservo has no component 'nonsense'; its components are: ${modules}")
string(FIND "${out_line}" "${expected}" at)
if(status EQUAL 0 OR at EQUAL -1)
  message(FATAL_ERROR "PackageConsumer: COMPONENTS nonsense gave status ${status}, not the failure \"${expected}\":\n${out}")
endif()
message(STATUS "an unknown component fails: ${expected}")

build_with_pkg_config()

# The installed examples, each with its own CMakeLists.txt, run as examples/CMakeLists.txt says
# (EXAMPLE_RUNS: one line "<name> <argument>..." per example).
if(NOT EXAMPLE_RUNS OR NOT EXISTS "${EXAMPLE_RUNS}")
  message(STATUS "the examples are not built here (VSERVO_EXAMPLES=OFF): their installed copies are not checked")
  return()
endif()
set(examples_dir ${prefix}/share/vservo/examples)
file(STRINGS ${EXAMPLE_RUNS} runs)
# The C++ examples: the folders with a CMakeLists.txt (examples/python holds the Python package's).
file(GLOB installed RELATIVE ${examples_dir} ${examples_dir}/*/CMakeLists.txt)
list(TRANSFORM installed REPLACE "/CMakeLists.txt$" "")
set(listed "")
foreach(line IN LISTS runs)
  string(REPLACE "{share}" "${prefix}/share/vservo" line "${line}")
  separate_arguments(arguments UNIX_COMMAND "${line}")
  list(POP_FRONT arguments example)
  list(APPEND listed ${example})
  build_project(example-${example} ${examples_dir}/${example})
  run("run the installed example ${example}" ${WORK_DIR}/projects/example-${example}/${example} ${arguments})
endforeach()
set(listed_sorted ${listed})
list(SORT listed_sorted)
if(NOT installed STREQUAL listed_sorted)
  message(FATAL_ERROR "PackageConsumer: installed examples '${installed}', examples/CMakeLists.txt lists '${listed}'")
endif()
list(LENGTH listed count)
message(STATUS "${count} installed examples built and run")
