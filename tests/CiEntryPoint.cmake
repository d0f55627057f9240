# SPDX-License-Identifier: GPL-2.0-or-later
# .ci/run: without the course data it fails, naming the folder, before building anything;
# with it, it runs `make test` then `make test-sanitize` with VSERVO_REQUIRE_SHARED_DATA=1.
# A stand-in `make` on PATH records its calls, so the test never builds.
# Run by ctest ci_entry_point: -DSOURCE_DIR=<project> -DWORK_DIR=<scratch>.
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR}/bin ${WORK_DIR}/data)
file(WRITE ${WORK_DIR}/bin/make "#!/bin/sh\necho \"make $* REQUIRE=$VSERVO_REQUIRE_SHARED_DATA\" >> ${WORK_DIR}/calls.txt\n")
file(CHMOD ${WORK_DIR}/bin/make PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
set(path "${WORK_DIR}/bin:$ENV{PATH}")

function(run_ci data)
  file(REMOVE ${WORK_DIR}/calls.txt)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env PATH=${path} VSERVO_SHARED_DATA=${data} bash ${SOURCE_DIR}/.ci/run
                  RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
  set(calls "")
  if(EXISTS ${WORK_DIR}/calls.txt)
    file(READ ${WORK_DIR}/calls.txt calls)
  endif()
  set(rc ${rc} PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
  set(calls "${calls}" PARENT_SCOPE)
endfunction()

run_ci(${WORK_DIR}/missing)
if(rc EQUAL 0 OR NOT err MATCHES "${WORK_DIR}/missing is missing")
  message(FATAL_ERROR "CiEntryPoint: without the data .ci/run gave exit ${rc} and '${err}'")
endif()
if(NOT calls STREQUAL "")
  message(FATAL_ERROR "CiEntryPoint: without the data .ci/run still ran: ${calls}")
endif()

run_ci(${WORK_DIR}/data)
set(expected "make test REQUIRE=1\nmake test-sanitize REQUIRE=1\n")
if(NOT rc EQUAL 0 OR NOT calls STREQUAL expected)
  message(FATAL_ERROR "CiEntryPoint: with the data .ci/run gave exit ${rc}, ran '${calls}', expected '${expected}'")
endif()
message(STATUS ".ci/run refuses a missing data folder and runs both suites with the data required")
