# SPDX-License-Identifier: GPL-2.0-or-later
# The example programs: short, read top to bottom, each linking only the vservo modules whose
# headers it includes (ViSP and OpenCV come with them). Each folder <name>/ holds <name>.cpp and
# the CMakeLists.txt that builds it against an installed vservo (installed with it to
# <prefix>/share/vservo/examples/<name>, cmake/VservoPackage.cmake); here, its find_package(vservo)
# finds this build (cmake/VservoPackage.cmake writes that package). ctest runs each on a short case.
set(vservo_DIR ${VSERVO_IN_TREE_PACKAGE_DIR})

# vservo_add_example(<name> [RUN <argument>...]): builds examples/<name>/ here. RUN is how ctest
# package_consumer runs the installed copy: briefly and without a window ({share} stands for the
# installed share/vservo).
set(VSERVO_EXAMPLE_RUNS_FILE ${CMAKE_CURRENT_BINARY_DIR}/installed_example_runs.txt)
file(WRITE ${VSERVO_EXAMPLE_RUNS_FILE} "")
function(vservo_add_example name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "RUN")
  add_subdirectory(${name})
  vservo_configure_target(${name})
  list(JOIN ARG_RUN " " run)
  file(APPEND ${VSERVO_EXAMPLE_RUNS_FILE} "${name} ${run}\n")
endfunction()

vservo_add_example(detect_marker RUN --no-display)
vservo_add_example(ibvs_free_camera)
vservo_add_example(pa10_closed_loop RUN color {share}/motions/fast.txt 5)
vservo_add_example(viper850_closed_loop RUN {share}/motions/smooth_fast.txt)

if(VSERVO_TESTS)
  set(apriltag_benchmark /usr/share/visp-images-data/ViSP-images/AprilTag/benchmark/640x480)
  set(fast_motion ${vservo_SOURCE_DIR}/data/motions/fast.txt)
  # A view the program renders; a real image (ViSP's tag 36h11 id 0); a real image without the marker.
  add_test(NAME example_detect_marker COMMAND detect_marker --no-display)
  add_test(NAME example_detect_marker_image COMMAND detect_marker --no-display apriltag ${apriltag_benchmark}/tag36_11_640x480.png)
  add_test(NAME example_detect_marker_not_found COMMAND detect_marker --no-display color ${apriltag_benchmark}/tag16_05_640x480.png)
  set_tests_properties(example_detect_marker_not_found PROPERTIES WILL_FAIL TRUE)
  add_test(NAME example_ibvs_free_camera COMMAND ibvs_free_camera)
  # The fast motion's first second: the marker's jump and the arm catching up.
  add_test(NAME example_pa10_closed_loop
           COMMAND pa10_closed_loop color ${fast_motion} 20)
  # --help prints the usage; a bad STEPS is refused by name.
  add_test(NAME example_pa10_closed_loop_help COMMAND pa10_closed_loop --help)
  set_tests_properties(example_pa10_closed_loop_help PROPERTIES PASS_REGULAR_EXPRESSION "usage: pa10_closed_loop .*STEPS")
  add_test(NAME example_pa10_closed_loop_bad_steps COMMAND pa10_closed_loop color ${fast_motion} 2x)
  set_tests_properties(example_pa10_closed_loop_bad_steps PROPERTIES WILL_FAIL TRUE)
  add_test(NAME example_pa10_closed_loop_bad_steps_message COMMAND pa10_closed_loop color ${fast_motion} 0)
  set_tests_properties(example_pa10_closed_loop_bad_steps_message PROPERTIES
                       PASS_REGULAR_EXPRESSION "STEPS must be a whole number >= 1, got '0'")
  # ViSP's simulated Viper 850 through the generic vpRobot adapter, on the short smooth motion (4 s).
  add_test(NAME example_viper850_closed_loop
           COMMAND viper850_closed_loop ${PROJECT_SOURCE_DIR}/data/motions/smooth_fast.txt)
endif()
