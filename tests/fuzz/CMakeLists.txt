# Fuzz targets. Each fuzz_<name>.cpp defines LLVMFuzzerTestOneInput and is built twice:
#  - replay_<name>: with any compiler, driven by replay_main.cpp (a bounded, deterministic
#    run over the corpus and its mutations); ctest runs it, so `make test` fuzzes a little;
#  - fuzz_<name>: with clang and VSERVO_FUZZ=ON, a real libFuzzer binary (`make fuzz`).
set(VSERVO_FUZZ_TARGETS motion_file ground_truth sequence_spec detectors)
set(VSERVO_FUZZ_REPLAY_RUNS_motion_file 20000)
set(VSERVO_FUZZ_REPLAY_RUNS_ground_truth 3000)
set(VSERVO_FUZZ_REPLAY_RUNS_sequence_spec 3000)
set(VSERVO_FUZZ_REPLAY_RUNS_detectors 3000)

foreach(name IN LISTS VSERVO_FUZZ_TARGETS)
  add_executable(replay_${name} fuzz_${name}.cpp replay_main.cpp)
  target_link_libraries(replay_${name} PRIVATE vservo_synth)
  vservo_configure_target(replay_${name})
  add_test(NAME fuzz_replay_${name}
           COMMAND replay_${name} --runs ${VSERVO_FUZZ_REPLAY_RUNS_${name}}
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
