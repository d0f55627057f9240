# SPDX-License-Identifier: GPL-2.0-or-later
# Benchmark binaries: google-benchmark micro-benchmarks and the detector tables.
file(GLOB VSERVO_MICROBENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/micro_*.cpp)
if(VSERVO_MICROBENCH_SOURCES)
  add_executable(vservo_microbench ${VSERVO_MICROBENCH_SOURCES})
  target_link_libraries(vservo_microbench PRIVATE vservo_loop benchmark::benchmark_main)
  vservo_configure_target(vservo_microbench)
endif()

# The detector tables on the real sequences (vservo_bench --real ../shared/data/real).
add_executable(vservo_bench vservo_bench.cpp ClassicalColorBaseline.cpp ClassicalLineBaseline.cpp TextureBaseline.cpp
                            TextureBench.cpp AprilTagBench.cpp LoopViewBench.cpp)
target_include_directories(vservo_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vservo_bench PRIVATE vservo_loop vservo_eval vservo_synth)
vservo_configure_target(vservo_bench)
