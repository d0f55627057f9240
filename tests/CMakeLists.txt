# SPDX-License-Identifier: GPL-2.0-or-later
include(GoogleTest)

# One test binary; tests/<module>/test_<File>.cpp holds the tests of src/<module>/<File>
# (tests/apps the command-line tests, tests/reliability the cross-cutting ones, tests/support
# the shared helpers). The checks of the kinematics and the servo law are compiled once into an
# object library that also makes vservo_verification, the small binary `make report` runs
# without building the whole suite.
set(VSERVO_VERIFICATION_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/robot/test_Pa10Kinematics.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/robot/test_PoseConversion.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/control/test_ServoController.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/loop/test_TrackingExperiment.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/apps/test_cmd_fk.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/apps/test_cmd_track.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/apps/test_cmd_sweep.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/robot/test_VelocityLimit.cpp)
file(GLOB_RECURSE VSERVO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
list(REMOVE_ITEM VSERVO_TEST_SOURCES ${VSERVO_VERIFICATION_SOURCES})

function(vservo_test_settings target)
  target_link_libraries(${target} PRIVATE vservo_cli GTest::gtest)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE
    VSERVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    VSERVO_VSERVO_BINARY="$<TARGET_FILE:vservo>"
    VSERVO_DEMO_BINARY="$<TARGET_FILE:vservo-demo-color>"
    VSERVO_BENCH_BINARY="$<$<TARGET_EXISTS:vservo_bench>:$<TARGET_FILE:vservo_bench>>"
    VSERVO_PYTHON_INTERPRETER="${VSERVO_PYTHON_EXECUTABLE}")
  add_dependencies(${target} vservo)
  vservo_configure_target(${target})
endfunction()

add_library(vservo_verification_objects OBJECT ${VSERVO_VERIFICATION_SOURCES})
vservo_test_settings(vservo_verification_objects)

add_executable(vservo_verification $<TARGET_OBJECTS:vservo_verification_objects>)
vservo_test_settings(vservo_verification)
target_link_libraries(vservo_verification PRIVATE GTest::gtest_main)

add_executable(vservo_tests ${VSERVO_TEST_SOURCES} $<TARGET_OBJECTS:vservo_verification_objects>)
# Which of main's reference runs ServoLoop.StepsCsvIsMainsAt12698bc compares with.
if(BUILD_SHARED_LIBS)
  set(VSERVO_TEST_SHARED_LIBS 1)
else()
  set(VSERVO_TEST_SHARED_LIBS 0)
endif()
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/loop/test_ServoLoop.cpp PROPERTIES
                            COMPILE_DEFINITIONS VSERVO_TEST_SHARED_LIBS=${VSERVO_TEST_SHARED_LIBS})
vservo_test_settings(vservo_tests)
target_link_libraries(vservo_tests PRIVATE GTest::gtest_main)
# The tests' scratch files (std::filesystem::temp_directory_path(), Python's tempfile) go under
# this build tree: test runs of several trees at once (the sanitizer build, a second checkout)
# never share a file.
set(VSERVO_TEST_TMPDIR ${CMAKE_CURRENT_BINARY_DIR}/tmp)
file(MAKE_DIRECTORY ${VSERVO_TEST_TMPDIR})
gtest_discover_tests(vservo_tests TEST_LIST vservo_tests_cases DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 600 ENVIRONMENT "TMPDIR=${VSERVO_TEST_TMPDIR}")

# Labels, by which the Makefile selects tests (ctest -L / -LE, never by name):
#   slow           a minute or more on one core (Release)
#   sanitize-skip  left out of `make test-sanitize`, to keep CI under 30 minutes: the hard
#                  rendered views of the detectors (their code runs sanitized in the detectors'
#                  other tests; rendering the blurred, occluded views is what takes the time); the soak (10^5
#                  closed-loop steps; over 5 minutes under the sanitizers, and no code the other
#                  closed-loop tests do not reach) and the table of bad values for every numeric
#                  option (some 250 runs of the commands; the parsers it reaches are run in-process
#                  by ReliabilityNumbers); the table of faults for every writing command (some 40
#                  runs; the commits it reaches run under the sanitizers in ReliabilityFaults' other
#                  cases) and servo's options against library loops (the loop runs in ClosedLoop's
#                  tests); package_consumer, _headers and _shared, because a
#                  program linking the sanitized static libraries would need the sanitizer's
#                  link flags, which the installed package does not carry; report_smoke and
#                  compare_builds, which test the report tools on runs of commands the rest of
#                  the suite covers; ServoLoop.StepsCsvIsMainsAt12698bc, whose reference is the
#                  Release build's numbers to 1e-9 (the instrumented build rounds differently: a
#                  1e-7 difference in the joint velocity at step 7 grows through the closed loop;
#                  the loop's code runs sanitized in the other ServoLoop tests); SceneCoverage's
#                  runs over every frame of every motion file (the renderer and the loop run
#                  sanitized in the other SceneCoverage, SceneRenderer and ClosedLoop tests)
#   gui            draws in a window: needs an X display (it starts an Xvfb server of its own)
#   reliability    prints what it checked ("checked ..."), which `make reliability` collects
#                  for docs/reliability.md
#   report         the report and developer tools of tools/report on real runs of the commands
# The GoogleTest cases are known only once the binary is built, so they are labelled by rules
# "LABEL,LABEL... REGEX" on their names SUITE.NAME, applied when ctest reads the discovered cases
# (LabelDiscoveredTests.cmake); ctest test_labels fails when a rule matches no case.
set(VSERVO_TEST_LABEL_RULES
  [[slow,sanitize-skip,reliability ^Soak\.]]
  [[slow,sanitize-skip,reliability ^ReliabilityCli\.EveryNumericOption]]
  [[slow,sanitize-skip,reliability ^ReliabilityFaults\.AnIncompleteRunLeavesThePreviousOutputAndFails$]]
  [[slow,sanitize-skip,reliability ^ReliabilityOptions\.ServoOptionsTakeEffect$]]
  [[sanitize-skip ^ServoLoop\.StepsCsvIsMainsAt12698bc$|^SceneCoverage\.EveryFrameOfThe]]
  [[sanitize-skip ^LineGrid/HardLineGridViews\.|^ColorAndTexture/HardView\.|^Markers/RandomHardViews\.]]
  [[reliability ^Reliability]]
  [[reliability ^DetectorRobustness\.]]
  [[reliability VelocityLimitProperty\.]]
  [[reliability ^ServoLaw\.FiniteAndBounded]]
  [[reliability ^JointLimitAvoidance\.AJointInItsZone]]
  [[gui ^DetectionWindow\.(DrawsThePointsAndTheCentreOverTheFrame|DetectCommandOpensItOnEveryFrame)$]]
  [[gui ^ServoWindow\.]])
set(VSERVO_TEST_LABEL_RULES_FILE ${CMAKE_CURRENT_BINARY_DIR}/test_label_rules.txt)
list(JOIN VSERVO_TEST_LABEL_RULES "\n" rules)
file(CONFIGURE OUTPUT ${VSERVO_TEST_LABEL_RULES_FILE} CONTENT "${rules}\n" @ONLY)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/vservo_tests_labels.cmake @ONLY CONTENT [[
set(label_cases "${vservo_tests_cases}")
set(label_rules_file [==[@VSERVO_TEST_LABEL_RULES_FILE@]==])
include([==[@CMAKE_CURRENT_SOURCE_DIR@/LabelDiscoveredTests.cmake]==])
]])
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/vservo_tests_labels.cmake)
add_test(NAME test_labels
  COMMAND ${CMAKE_COMMAND} -DCTEST=${CMAKE_CTEST_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DRULES_FILE=${VSERVO_TEST_LABEL_RULES_FILE} -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckTestLabels.cmake)

# Every real-data test against fake copies of ../shared/data (no data, an empty folder, ground
# truth with headers only, empty frame folders): each must skip or fail naming what is missing.
add_test(NAME fake_shared_data
  COMMAND ${VSERVO_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fake_shared_data.py $<TARGET_FILE:vservo_tests>)
set_tests_properties(fake_shared_data PROPERTIES ENVIRONMENT "TMPDIR=${VSERVO_TEST_TMPDIR}" SKIP_RETURN_CODE 77
                     TIMEOUT 600)

# `vservo servo --robot viper850|afma6` (ViSP's simulated Viper 850 and Afma6, stepped in real time)
# on the short smooth motion: each must track (0 lost frames) within its velocity limits.
foreach(arm viper850 afma6)
  add_test(NAME servo_${arm}
    COMMAND vservo servo --marker color --robot ${arm} --motion ${PROJECT_SOURCE_DIR}/data/motions/smooth_fast.txt
            --dt 0.05 --tau 0.003 --out ${VSERVO_TEST_TMPDIR}/servo_${arm})
  set_tests_properties(servo_${arm} PROPERTIES
                       PASS_REGULAR_EXPRESSION "lost frames 0/80, tracked\n  max \\|qd\\|/limit (0\\.[0-9]+|1)," TIMEOUT 300)
endforeach()

# The Python tests of tests/report (Debian's interpreter): the report generator and checker, the
# developer tools, the docs.
add_test(NAME report_tools
  COMMAND ${VSERVO_PYTHON_EXECUTABLE} -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/report -p "test_*.py")
set_tests_properties(report_tools PROPERTIES LABELS report ENVIRONMENT "TMPDIR=${VSERVO_TEST_TMPDIR}")

# Every source file carries the licence line (tools/report/spdx_headers.py --apply adds it).
add_test(NAME spdx_headers COMMAND ${VSERVO_PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/report/spdx_headers.py --check ${PROJECT_SOURCE_DIR})
set_tests_properties(spdx_headers PROPERTIES LABELS report)

# The Python package (src/python) through pytest, against the built vservo command: tests/python.
if(VSERVO_PYTHON)
  add_test(NAME python_package
    COMMAND ${VSERVO_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_package PROPERTIES TIMEOUT 600 ENVIRONMENT
                       "PYTHONPATH=${PROJECT_BINARY_DIR}/python;VSERVO_EXE=$<TARGET_FILE:vservo>;TMPDIR=${VSERVO_TEST_TMPDIR}")
  # examples/python: detection on the course's colour frames (without them a skip, or a failure
  # with VSERVO_REQUIRE_SHARED_DATA=1).
  add_test(NAME example_python_detect_folder
    COMMAND sh -c "frames=\${VSERVO_SHARED_DATA:-${PROJECT_SOURCE_DIR}/../shared/data}/real/marker_color; \
                   [ -d \"\$frames\" ] || { echo \"no course frames at \$frames\"; \
                   [ \"\$VSERVO_REQUIRE_SHARED_DATA\" = 1 ] && exit 1; exit 77; }; \
                   exec ${VSERVO_PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/detect_folder.py \
                   --out ${VSERVO_TEST_TMPDIR}/python_points.png \"\$frames\"")
  set_tests_properties(example_python_detect_folder PROPERTIES SKIP_RETURN_CODE 77
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
  # examples/python: the closed loop from Python, each delay compensation on the shipped smooth_fast motion.
  add_test(NAME example_python_servo_run
    COMMAND ${VSERVO_PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/servo_run.py
            --out ${VSERVO_TEST_TMPDIR}/python_servo_error.png)
  set_tests_properties(example_python_servo_run PROPERTIES ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
endif()

# make report on a small run: its experiments, templates, generator and checker fit together.
find_program(VSERVO_GNU_MAKE NAMES make gmake REQUIRED)
add_test(NAME report_smoke
  COMMAND ${CMAKE_COMMAND} -DMAKE=${VSERVO_GNU_MAKE} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DWORK_DIR=${VSERVO_TEST_TMPDIR}/report_smoke -P ${CMAKE_CURRENT_SOURCE_DIR}/ReportSmoke.cmake)
set_tests_properties(report_smoke PROPERTIES LABELS "report;sanitize-skip" TIMEOUT 300
                     ENVIRONMENT "TMPDIR=${VSERVO_TEST_TMPDIR}")

# tools/report/compare_builds.py on the build compared with itself: every CSV identical.
add_test(NAME compare_builds
  COMMAND ${CMAKE_COMMAND} -DPYTHON=${VSERVO_PYTHON_EXECUTABLE} -DSCRIPT=${PROJECT_SOURCE_DIR}/tools/report/compare_builds.py
          -DVSERVO=$<TARGET_FILE:vservo> -DWORK_DIR=${VSERVO_TEST_TMPDIR}/compare_builds
          -P ${CMAKE_CURRENT_SOURCE_DIR}/CompareBuilds.cmake)
set_tests_properties(compare_builds PROPERTIES LABELS "report;sanitize-skip" TIMEOUT 600
                     ENVIRONMENT "TMPDIR=${VSERVO_TEST_TMPDIR}")

# No file of a module includes a header of a module its CMakeLists does not list in DEPENDS; and
# the check itself finds a planted forbidden include.
add_test(NAME module_includes COMMAND ${CMAKE_COMMAND} -DRULES=${PROJECT_BINARY_DIR}/module_rules.txt
                                      -P ${PROJECT_SOURCE_DIR}/cmake/CheckModuleIncludes.cmake)
add_test(NAME module_includes_finds_a_forbidden_include
  COMMAND ${CMAKE_COMMAND} -DCHECKER=${PROJECT_SOURCE_DIR}/cmake/CheckModuleIncludes.cmake
          -DWORK_DIR=${VSERVO_TEST_TMPDIR}/module_includes -P ${CMAKE_CURRENT_SOURCE_DIR}/PlantedForbiddenInclude.cmake)

add_subdirectory(fuzz)
# The marker inputs of the detectors' fuzz corpus are what tests/fuzz/make_marker_corpus.py writes.
add_test(NAME fuzz_marker_corpus
  COMMAND ${CMAKE_COMMAND} -DPYTHON=${VSERVO_PYTHON_EXECUTABLE} -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/fuzz/make_marker_corpus.py
          -DCORPUS=${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/detectors -DWORK_DIR=${VSERVO_TEST_TMPDIR}/fuzz_marker_corpus
          -P ${CMAKE_CURRENT_SOURCE_DIR}/FuzzMarkerCorpus.cmake)

# `vservo --version` prints project(VERSION).
add_test(NAME vservo_version COMMAND ${CMAKE_COMMAND} -DVSERVO=$<TARGET_FILE:vservo> -DEXPECTED=${PROJECT_VERSION}
                                     -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckVersionOutput.cmake)

# CI's entry point refuses to run without the course data (a stand-in make: nothing is built).
add_test(NAME ci_entry_point
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${VSERVO_TEST_TMPDIR}/ci_entry_point
          -P ${CMAKE_CURRENT_SOURCE_DIR}/CiEntryPoint.cmake)

# A vservo-demo-<marker> for each marker the binary registers, and for no other.
add_test(NAME demo_markers COMMAND ${CMAKE_COMMAND} -DVSERVO=$<TARGET_FILE:vservo> -P ${CMAKE_CURRENT_SOURCE_DIR}/DemoMarkers.cmake)

# vservo-demo-color --out DIR puts the video into DIR too.
add_test(NAME demo_out_folder
  COMMAND ${CMAKE_COMMAND} -DDEMO=$<TARGET_FILE:vservo-demo-color> -DMOTION=${PROJECT_SOURCE_DIR}/data/motions/fast.txt
          -DWORK_DIR=${VSERVO_TEST_TMPDIR}/demo_out_folder -P ${CMAKE_CURRENT_SOURCE_DIR}/DemoOutFolder.cmake)

# The installed package (tests/PackageConsumer.cmake says what each part checks): package_consumer
# installs this build into a scratch prefix and builds tests/consumer, a pkg-config command line
# and the installed examples against it; package_headers compiles each installed header alone;
# package_shared runs the consumer against shared libraries: this build's when it is shared (as
# `make test` configures it), otherwise libraries built anew with BUILD_SHARED_LIBS=ON (two
# compile jobs, hence PROCESSORS 2).
find_program(VSERVO_PKG_CONFIG NAMES pkg-config pkgconf)
foreach(part IN ITEMS consumer headers shared)
  add_test(NAME package_${part}
    COMMAND ${CMAKE_COMMAND} -DPART=${part} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DBUILD_IS_SHARED=$<BOOL:${BUILD_SHARED_LIBS}>
            -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DWORK_DIR=${VSERVO_TEST_TMPDIR}/package_${part}
            -DGENERATOR=${CMAKE_GENERATOR} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
            -DCOMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
            -DPKG_CONFIG=${VSERVO_PKG_CONFIG} -DJOBS=$<IF:$<STREQUAL:${part},shared>,2,1>
            -DPYTHON=$<$<BOOL:${VSERVO_PYTHON}>:${VSERVO_PYTHON_EXECUTABLE}>
            -DEXAMPLE_RUNS=${PROJECT_BINARY_DIR}/examples/installed_example_runs.txt
            -P ${CMAKE_CURRENT_SOURCE_DIR}/PackageConsumer.cmake)
  set_tests_properties(package_${part} PROPERTIES TIMEOUT 600 LABELS sanitize-skip)
endforeach()
if(NOT BUILD_SHARED_LIBS)
  # Cold (no ccache, as in a fresh container) it compiles every module anew: allow it a long time.
  set_tests_properties(package_shared PROPERTIES PROCESSORS 2 TIMEOUT 1800 LABELS "slow;sanitize-skip")
endif()
