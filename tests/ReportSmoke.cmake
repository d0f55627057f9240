# SPDX-License-Identifier: GPL-2.0-or-later
# cmake -DMAKE=<GNU make> -DSOURCE_DIR=<vservo source> -DBUILD_DIR=<vservo build> -DWORK_DIR=<scratch>
#       -P ReportSmoke.cmake
#
# `make report` on a small run: the report's experiments (make report-data) without the course
# data, on the first 12 poses of the project's fast and smooth motions (under their names, which
# the templates select rows by), with the colour marker only, one synthetic sequence of four
# frames and a sensitivity sweep of two factors; then the report filled from them and checked
# (make report-write). A template, a tool or a check that no longer fit together fails here in
# a minute instead of at the end of a full run.
cmake_minimum_required(VERSION 3.22)
include(${CMAKE_CURRENT_LIST_DIR}/RequireArguments.cmake)
require_arguments(MAKE SOURCE_DIR BUILD_DIR WORK_DIR)

file(REMOVE_RECURSE ${WORK_DIR})
file(READ ${SOURCE_DIR}/data/sequences/color_easy.yml spec)
string(REGEX REPLACE "\nframes: [0-9]+" "\nframes: 4" spec "${spec}")
set(spec_file ${WORK_DIR}/specs/color_smoke.yml)
file(WRITE ${spec_file} "${spec}")
foreach(motion IN ITEMS fast smooth)
  file(STRINGS ${SOURCE_DIR}/data/motions/${motion}.txt poses LIMIT_COUNT 12)
  list(JOIN poses "\n" poses)
  file(WRITE ${WORK_DIR}/motions/${motion}.txt "${poses}\n")
endforeach()

# The make that runs ctest (make test) must not hand its job flags to these two.
unset(ENV{MAKEFLAGS})
unset(ENV{MFLAGS})
set(report ${WORK_DIR}/report)
foreach(target IN ITEMS report-data report-write)
  execute_process(COMMAND ${MAKE} -C ${SOURCE_DIR} --no-print-directory ${target}
                          BUILD_DIR=${BUILD_DIR} REPORT_DIR=${report} SHARED=${WORK_DIR}/no-course-data
                          MOTIONS=${WORK_DIR}/motions/fast.txt
                          "SERVO_MOTIONS=${WORK_DIR}/motions/fast.txt ${WORK_DIR}/motions/smooth.txt"
                          SEQUENCE_SPECS=${spec_file} CONDITION_SPECS= "LIST_MARKERS=echo color"
                          "REPORT_SENSITIVITY=--samples 1 --factors tilt_x_deg,distance_m"
                  RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "ReportSmoke: make ${target} failed (${status}):\n${output}")
  endif()
endforeach()
message(STATUS "${output}")

# What the small run must have put into the report: its two closed-loop runs (the colour marker
# on the fast and the smooth motion) and the branch without the course data.
file(READ ${report}/REPORT.md text)
foreach(expected IN ITEMS "Of the 2 runs," "were not available to this run")
  string(FIND "${text}" "${expected}" at)
  if(at LESS 0)
    message(FATAL_ERROR "ReportSmoke: ${report}/REPORT.md does not say '${expected}'")
  endif()
endforeach()
