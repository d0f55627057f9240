# SPDX-License-Identifier: GPL-2.0-or-later
# For the tests' cmake -P scripts: require_arguments(VARIABLE...) stops the script, naming it and
# the first -DVARIABLE=... it was not given.
function(require_arguments)
  get_filename_component(script ${CMAKE_SCRIPT_MODE_FILE} NAME_WE)
  foreach(variable IN LISTS ARGN)
    if(NOT ${variable})
      message(FATAL_ERROR "${script}: give -D${variable}=...")
    endif()
  endforeach()
endfunction()
