# SPDX-License-Identifier: GPL-2.0-or-later
# Fuzz targets. Each fuzz_<name>.cpp defines LLVMFuzzerTestOneInput and is built twice:
#  - replay_<name>: with any compiler, driven by replay_main.cpp (a bounded, deterministic
#    run over the corpus and its mutations); ctest runs it, so `make test` fuzzes a little;
#  - fuzz_<name>: with clang and VSERVO_FUZZ=ON, a real libFuzzer binary (`make fuzz`).
# The targets and their replay runs: targets.txt, which the Makefile reads too; every
# fuzz_<name>.cpp must be listed there, or it would be neither built nor run.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/targets.txt)
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/targets.txt lines REGEX "^[^#]")
file(GLOB sources RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(line IN LISTS lines)
  if(NOT line MATCHES "^([a-z_]+) ([1-9][0-9]*)$")
    message(FATAL_ERROR "tests/fuzz/targets.txt: '${line}' is not 'name runs'")
  endif()
  set(name ${CMAKE_MATCH_1})
  set(runs ${CMAKE_MATCH_2})
  list(REMOVE_ITEM sources fuzz_${name}.cpp)
  add_executable(replay_${name} fuzz_${name}.cpp replay_main.cpp)
  target_link_libraries(replay_${name} PRIVATE vservo_synth)
  vservo_configure_target(replay_${name})
  add_test(NAME fuzz_replay_${name}
           COMMAND replay_${name} --runs ${runs}
                   --max-len 8192 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(fuzz_replay_${name} PROPERTIES TIMEOUT 600)

  if(VSERVO_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      message(FATAL_ERROR "VSERVO_FUZZ needs clang (configure with -DCMAKE_CXX_COMPILER=clang++)")
    endif()
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE vservo_synth)
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    vservo_configure_target(fuzz_${name})
  endif()
endforeach()
if(sources)
  message(FATAL_ERROR "tests/fuzz/targets.txt does not list ${sources}")
endif()
