# SPDX-License-Identifier: GPL-2.0-or-later
# cmake -DCHECKER=<CheckModuleIncludes.cmake> -DWORK_DIR=<dir> -P PlantedForbiddenInclude.cmake
#
# Builds two modules in WORK_DIR, "low" and "high" (high DEPENDS low), and runs the checker:
# it must pass on the clean tree, then fail, naming the file and the module, once low includes
# a header of high.
cmake_minimum_required(VERSION 3.22)
file(REMOVE_RECURSE "${WORK_DIR}")
file(WRITE "${WORK_DIR}/low/Low.h" "#pragma once\n#include <vector>\n")
file(WRITE "${WORK_DIR}/high/High.h" "#pragma once\n#include <vservo/low/Low.h>\n")
file(WRITE "${WORK_DIR}/rules.txt" "low ${WORK_DIR}/low\nhigh ${WORK_DIR}/high low\n")

function(run_checker outcome)
  execute_process(COMMAND ${CMAKE_COMMAND} -DRULES=${WORK_DIR}/rules.txt -P ${CHECKER}
                  RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
  set(${outcome}_result "${result}" PARENT_SCOPE)
  set(${outcome}_output "${output}" PARENT_SCOPE)
endfunction()

run_checker(clean)
if(NOT clean_result EQUAL 0)
  message(FATAL_ERROR "the checker refused a clean tree:\n${clean_output}")
endif()

file(WRITE "${WORK_DIR}/low/Low.cpp" "#include <vservo/low/Low.h>\n#include <vservo/high/High.h>\n")
run_checker(planted)
if(planted_result EQUAL 0)
  message(FATAL_ERROR "the checker accepted low/Low.cpp including <vservo/high/High.h>:\n${planted_output}")
endif()
foreach(expected "low/Low.cpp" "uses module 'high'" "module 'low' may use only: low")
  string(FIND "${planted_output}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the checker's message lacks '${expected}':\n${planted_output}")
  endif()
endforeach()
message(STATUS "the planted include was found:\n${planted_output}")
