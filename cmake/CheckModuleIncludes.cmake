# SPDX-License-Identifier: GPL-2.0-or-later
# cmake -DRULES=<file> -P CheckModuleIncludes.cmake
#
# Fails when a source file of a module includes <vservo/<other>/...> (or "<other>/...") for a
# module <other> its CMakeLists does not list in DEPENDS. RULES holds one line per module:
# "<name> <dir> <dependency>..." (written by vservo_write_module_rules).
cmake_minimum_required(VERSION 3.22)
if(NOT RULES OR NOT EXISTS "${RULES}")
  message(FATAL_ERROR "CheckModuleIncludes: give -DRULES=<module rules file> (got '${RULES}')")
endif()
file(STRINGS "${RULES}" lines)
set(modules "")
foreach(line IN LISTS lines)
  string(STRIP "${line}" line)
  string(REPLACE " " ";" fields "${line}")
  list(POP_FRONT fields name dir)
  list(APPEND modules ${name})
  set(dir_${name} "${dir}")
  set(allowed_${name} ${name} ${fields})
endforeach()

set(violations 0)
foreach(name IN LISTS modules)
  file(GLOB_RECURSE files "${dir_${name}}/*.h" "${dir_${name}}/*.cpp")
  foreach(file IN LISTS files)
    file(STRINGS "${file}" includes REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]")
    set(number 0)
    foreach(include IN LISTS includes)
      if(include MATCHES "include[ \t]*[<\"](vservo/)?([a-z]+)/[^>\"]+[>\"]")
        set(used "${CMAKE_MATCH_2}")
        if(used IN_LIST modules AND NOT used IN_LIST allowed_${name})
          list(JOIN allowed_${name} ", " allowed)
          # NOTICE, not SEND_ERROR: CMake wraps error text at 80 columns, and one line per
          # finding is what a reader (or grep) wants.
          message(NOTICE "${file}: '${include}' uses module '${used}'; module '${name}' may use only: ${allowed}"
                         " (its DEPENDS in ${dir_${name}}/CMakeLists.txt)")
          math(EXPR violations "${violations} + 1")
        endif()
      endif()
    endforeach()
  endforeach()
endforeach()
list(LENGTH modules count)
if(violations GREATER 0)
  message(FATAL_ERROR "${violations} forbidden include(s) across ${count} modules")
endif()
message(STATUS "module includes: ${count} modules, every include within its declared dependencies")
