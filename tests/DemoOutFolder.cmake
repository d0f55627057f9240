# SPDX-License-Identifier: GPL-2.0-or-later
# vservo-demo-color --out DIR writes its results and its video into DIR, and nothing into the
# working directory's out/.
# Run by ctest demo_out_folder: -DDEMO=<vservo-demo-color> -DMOTION=<a motion file> -DWORK_DIR=<scratch>.
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
# The motion's first 4 poses: enough for a run that writes every file, in a few seconds.
file(STRINGS ${MOTION} poses LIMIT_COUNT 4)
list(JOIN poses "\n" text)
file(WRITE ${WORK_DIR}/short.txt "${text}\n")
unset(ENV{DISPLAY})
unset(ENV{WAYLAND_DISPLAY})
execute_process(COMMAND ${DEMO} --out ${WORK_DIR}/results --motion ${WORK_DIR}/short.txt --tau 0
                WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "DemoOutFolder: ${DEMO} exited with ${rc}:\n${out}${err}")
endif()
foreach(file IN ITEMS loop.avi steps.csv summary.csv)
  if(NOT EXISTS ${WORK_DIR}/results/${file})
    message(FATAL_ERROR "DemoOutFolder: no ${file} in ${WORK_DIR}/results (the --out folder)")
  endif()
endforeach()
if(EXISTS ${WORK_DIR}/out)
  message(FATAL_ERROR "DemoOutFolder: the demo wrote into ${WORK_DIR}/out although --out was given")
endif()
message(STATUS "results and video in the --out folder")
