# SPDX-License-Identifier: GPL-2.0-or-later
# cmake -DVSERVO=<vservo binary> -P DemoMarkers.cmake
#
# A vservo-demo-<marker> program beside vservo for every marker the binary registers
# (`vservo sensitivity --list-markers`, which the Makefile asks for its marker loops) and for no
# other: src/apps/CMakeLists.txt names the demos' markers itself, as CMake must before anything
# is built, and this keeps its list and the detectors' one the same.
cmake_minimum_required(VERSION 3.22)
include(${CMAKE_CURRENT_LIST_DIR}/RequireArguments.cmake)
require_arguments(VSERVO)
execute_process(COMMAND ${VSERVO} sensitivity --list-markers RESULT_VARIABLE status OUTPUT_VARIABLE listed
                ERROR_VARIABLE error)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "DemoMarkers: ${VSERVO} sensitivity --list-markers failed (${status}): ${error}")
endif()
string(STRIP "${listed}" listed)
string(REPLACE "\n" ";" markers "${listed}")
list(SORT markers)

get_filename_component(folder ${VSERVO} DIRECTORY)
file(GLOB demos RELATIVE ${folder} ${folder}/vservo-demo-*)
list(TRANSFORM demos REPLACE "^vservo-demo-" "")
list(SORT demos)
if(NOT demos STREQUAL markers)
  message(FATAL_ERROR "DemoMarkers: the detectors are '${markers}' but ${folder} holds demos for '${demos}' "
                      "(VSERVO_DEMO_MARKERS in src/apps/CMakeLists.txt)")
endif()
message(STATUS "a vservo-demo-<marker> for each of ${markers}")
