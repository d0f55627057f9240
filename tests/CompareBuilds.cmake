# SPDX-License-Identifier: GPL-2.0-or-later
# cmake -DPYTHON=<python3> -DSCRIPT=<tools/report/compare_builds.py> -DVSERVO=<vservo binary> -DWORK_DIR=<scratch>
#       -P CompareBuilds.cmake
#
# compare_builds.py with the build as both builds: it must run every command and find every CSV
# identical (the commands are deterministic once the measured times are blanked). The files are
# listed, so a comparison of nothing would fail too.
cmake_minimum_required(VERSION 3.22)
include(${CMAKE_CURRENT_LIST_DIR}/RequireArguments.cmake)
require_arguments(PYTHON SCRIPT VSERVO WORK_DIR)

file(REMOVE_RECURSE ${WORK_DIR})
# The course data where the other tests look for it (tests/SharedData.h).
set(shared "")
if(NOT "$ENV{VSERVO_SHARED_DATA}" STREQUAL "")
  set(shared --shared $ENV{VSERVO_SHARED_DATA})
endif()
execute_process(COMMAND ${PYTHON} ${SCRIPT} --base ${VSERVO} --new ${VSERVO} --out ${WORK_DIR} ${shared}
                RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE error)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "CompareBuilds: the build differs from itself (${status}):\n${output}${error}")
endif()
foreach(file IN ITEMS synth/ground_truth.csv synth/conditions.csv detect-synth/detections.csv track/steps.csv
                      servo-color/steps.csv servo-color/limits.csv servo-texture/steps.csv sweep/sweep.csv)
  string(FIND "${output}" "\n${file}: identical\n" at)
  if(at LESS 0)
    message(FATAL_ERROR "CompareBuilds: no line '${file}: identical' in:\n${output}")
  endif()
endforeach()
message(STATUS "${output}")
