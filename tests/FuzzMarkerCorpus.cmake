# SPDX-License-Identifier: GPL-2.0-or-later
# cmake -DPYTHON=<python3> -DSCRIPT=<tests/fuzz/make_marker_corpus.py> -DCORPUS=<tests/fuzz/corpus/detectors>
#       -DWORK_DIR=<scratch> -P FuzzMarkerCorpus.cmake
#
# The marker inputs of the committed detectors' corpus (marker_*) are what make_marker_corpus.py
# writes: the same files, byte for byte, so the script stays the way to regenerate them.
cmake_minimum_required(VERSION 3.22)
include(${CMAKE_CURRENT_LIST_DIR}/RequireArguments.cmake)
require_arguments(PYTHON SCRIPT CORPUS WORK_DIR)

file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
execute_process(COMMAND ${PYTHON} ${SCRIPT} ${WORK_DIR} RESULT_VARIABLE status ERROR_VARIABLE error)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "FuzzMarkerCorpus: ${SCRIPT} failed (${status}): ${error}")
endif()

file(GLOB written RELATIVE ${WORK_DIR} ${WORK_DIR}/marker_*)
file(GLOB committed RELATIVE ${CORPUS} ${CORPUS}/marker_*)
if(NOT written STREQUAL committed)
  message(FATAL_ERROR "FuzzMarkerCorpus: the script writes\n  ${written}\nthe corpus holds\n  ${committed}\n"
                      "(regenerate: ${PYTHON} ${SCRIPT} ${CORPUS})")
endif()
foreach(name IN LISTS written)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK_DIR}/${name} ${CORPUS}/${name} RESULT_VARIABLE differs)
  if(differs)
    message(FATAL_ERROR "FuzzMarkerCorpus: ${CORPUS}/${name} is not what ${SCRIPT} writes "
                        "(regenerate: ${PYTHON} ${SCRIPT} ${CORPUS})")
  endif()
endforeach()
list(LENGTH written count)
message(STATUS "${count} marker inputs of ${CORPUS} are the script's output")
