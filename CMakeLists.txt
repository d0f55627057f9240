# SPDX-License-Identifier: GPL-2.0-or-later
cmake_minimum_required(VERSION 3.22)
project(vservo VERSION 0.2.0 LANGUAGES CXX
        DESCRIPTION "Eye-in-hand image-based visual servoing on ViSP and OpenCV")
# The licence of every file (LICENSE; each file's SPDX line), named by the package files too.
set(VSERVO_LICENSE GPL-2.0-or-later)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Added to another project (add_subdirectory, FetchContent), vservo leaves the build type, -Werror,
# tests and benchmarks to that project.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VSERVO_WERROR "Treat warnings in vservo's own code as errors" ${PROJECT_IS_TOP_LEVEL})
option(VSERVO_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(VSERVO_BENCHMARKS "Build the benchmark binaries in bench/" ${PROJECT_IS_TOP_LEVEL})
option(VSERVO_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(VSERVO_EXAMPLES "Build the example programs in examples/" ${PROJECT_IS_TOP_LEVEL})
option(VSERVO_FUZZ "Build libFuzzer targets (needs clang; see `make fuzz`)" OFF)
option(VSERVO_APPS "Build the vservo command and the vservo-demo-* programs (the tests need them)" ON)
# The modules are static libraries unless BUILD_SHARED_LIBS is ON (cmake/VservoModule.cmake).
if(VSERVO_TESTS AND NOT VSERVO_APPS)
  message(FATAL_ERROR "VSERVO_TESTS needs VSERVO_APPS: the tests run the commands")
endif()

include(cmake/Dependencies.cmake)
include(cmake/CompilerOptions.cmake)
include(cmake/VservoModule.cmake)
include(cmake/VservoData.cmake)
# Installed, the programs of a shared build find the libraries in <prefix>/<libdir>.
if(BUILD_SHARED_LIBS)
  file(RELATIVE_PATH bin_to_lib /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_LIBDIR})
  set(CMAKE_INSTALL_RPATH "$ORIGIN/${bin_to_lib}")
endif()

# One folder, one module; each names the modules it may use, and comes after them.
add_subdirectory(src/core)
add_subdirectory(src/camera)
add_subdirectory(src/features)
add_subdirectory(src/robot)
add_subdirectory(src/control)
add_subdirectory(src/io)
add_subdirectory(src/sim)
add_subdirectory(src/eval)
add_subdirectory(src/synth)
add_subdirectory(src/loop)
if(VSERVO_APPS)
  add_subdirectory(src/apps)
endif()
if(VSERVO_PYTHON)
  add_subdirectory(src/python)
endif()
vservo_write_module_rules(${PROJECT_BINARY_DIR}/module_rules.txt)
include(cmake/VservoPackage.cmake)

if(VSERVO_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VSERVO_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(VSERVO_EXAMPLES)
  add_subdirectory(examples)
endif()
