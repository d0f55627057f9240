cmake_minimum_required(VERSION 3.25)
project(vservo VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VSERVO_WERROR "Treat warnings in vservo's own code as errors" ON)
option(VSERVO_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(VSERVO_BENCHMARKS "Build the benchmark binaries in bench/" ON)
option(VSERVO_TESTS "Build the GoogleTest suite" ON)
option(VSERVO_FUZZ "Build libFuzzer targets (needs clang; see `make fuzz`)" OFF)

include(cmake/Dependencies.cmake)
include(cmake/CompilerOptions.cmake)

add_subdirectory(src/features)
add_subdirectory(src/robot)
add_subdirectory(src/control)
add_subdirectory(src/sim)
add_subdirectory(src/apps)

if(VSERVO_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VSERVO_BENCHMARKS)
  add_subdirectory(bench)
endif()
