include(GoogleTest)

# One test binary; each file test_<topic>.cpp holds the tests of one topic. The checks of the
# kinematics and the servo law are compiled once into an object library that also makes
# vservo_verification, the small binary `make report` runs without building the whole suite.
set(VSERVO_VERIFICATION_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/test_pa10_kinematics.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_servo_law.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_tracking.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_velocity_limit.cpp)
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
    VSERVO_PYTHON_INTERPRETER="${VSERVO_PYTHON}")
  add_dependencies(${target} vservo)
  vservo_configure_target(${target})
endfunction()

add_library(vservo_verification_objects OBJECT ${VSERVO_VERIFICATION_SOURCES})
vservo_test_settings(vservo_verification_objects)

add_executable(vservo_verification $<TARGET_OBJECTS:vservo_verification_objects>)
vservo_test_settings(vservo_verification)
target_link_libraries(vservo_verification PRIVATE GTest::gtest_main)

add_executable(vservo_tests ${VSERVO_TEST_SOURCES} $<TARGET_OBJECTS:vservo_verification_objects>)
vservo_test_settings(vservo_tests)
target_link_libraries(vservo_tests PRIVATE GTest::gtest_main)
# The tests' scratch files (std::filesystem::temp_directory_path(), Python's tempfile) go under
# this build tree: test runs of several trees at once (the sanitizer build, a second checkout)
# never share a file.
set(VSERVO_TEST_TMPDIR ${CMAKE_CURRENT_BINARY_DIR}/tmp)
file(MAKE_DIRECTORY ${VSERVO_TEST_TMPDIR})
gtest_discover_tests(vservo_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ENVIRONMENT "TMPDIR=${VSERVO_TEST_TMPDIR}")

# Every real-data test against fake copies of ../shared/data (no data, an empty folder, ground
# truth with headers only, empty frame folders): each must skip or fail naming what is missing.
add_test(NAME fake_shared_data
  COMMAND ${VSERVO_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/fake_shared_data.py $<TARGET_FILE:vservo_tests>)
set_tests_properties(fake_shared_data PROPERTIES ENVIRONMENT "TMPDIR=${VSERVO_TEST_TMPDIR}" SKIP_RETURN_CODE 77
                     TIMEOUT 600)

# `vservo servo --robot viper850` (ViSP's simulated Viper 850, in real time) on the short smooth motion:
# it must track (0 lost frames) within the Viper's velocity limit.
add_test(NAME servo_viper850
  COMMAND vservo servo --marker color --robot viper850 --motion ${PROJECT_SOURCE_DIR}/data/motions/smooth_fast.txt
          --dt 0.05 --tau 0.003 --out ${VSERVO_TEST_TMPDIR}/servo_viper850)
set_tests_properties(servo_viper850 PROPERTIES PASS_REGULAR_EXPRESSION "lost frames 0/80, tracked\n  max \\|qd\\|/limit (0\\.[0-9]+|1)," TIMEOUT 300)

# The report generator and checker (Python, Debian's interpreter).
add_test(NAME report_tools
  COMMAND ${VSERVO_PYTHON} -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/report -p "test_*.py")
set_tests_properties(report_tools PROPERTIES ENVIRONMENT "TMPDIR=${VSERVO_TEST_TMPDIR}")

# No file of a module includes a header of a module its CMakeLists does not list in DEPENDS; and
# the check itself finds a planted forbidden include.
add_test(NAME module_includes COMMAND ${CMAKE_COMMAND} -DRULES=${PROJECT_BINARY_DIR}/module_rules.txt
                                      -P ${PROJECT_SOURCE_DIR}/cmake/CheckModuleIncludes.cmake)
add_test(NAME module_includes_finds_a_forbidden_include
  COMMAND ${CMAKE_COMMAND} -DCHECKER=${PROJECT_SOURCE_DIR}/cmake/CheckModuleIncludes.cmake
          -DWORK_DIR=${VSERVO_TEST_TMPDIR}/module_includes -P ${CMAKE_CURRENT_SOURCE_DIR}/PlantedForbiddenInclude.cmake)

add_subdirectory(fuzz)

# `vservo --version` prints project(VERSION).
add_test(NAME vservo_version COMMAND ${CMAKE_COMMAND} -DVSERVO=$<TARGET_FILE:vservo> -DEXPECTED=${PROJECT_VERSION}
                                     -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckVersionOutput.cmake)

# CI's entry point refuses to run without the course data (a stand-in make: nothing is built).
add_test(NAME ci_entry_point
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${VSERVO_TEST_TMPDIR}/ci_entry_point
          -P ${CMAKE_CURRENT_SOURCE_DIR}/CiEntryPoint.cmake)

# vservo-demo-color --out DIR puts the video into DIR too.
add_test(NAME demo_out_folder
  COMMAND ${CMAKE_COMMAND} -DDEMO=$<TARGET_FILE:vservo-demo-color> -DMOTION=${PROJECT_SOURCE_DIR}/data/motions/fast.txt
          -DWORK_DIR=${VSERVO_TEST_TMPDIR}/demo_out_folder -P ${CMAKE_CURRENT_SOURCE_DIR}/DemoOutFolder.cmake)

# The installed package: `cmake --install` into a scratch prefix, then tests/consumer, a separate
# project, finds it, builds against vservo::features and runs a detector.
add_test(NAME package_consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DWORK_DIR=${VSERVO_TEST_TMPDIR}/package_consumer
          -DGENERATOR=${CMAKE_GENERATOR} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
          -DCOMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/PackageConsumer.cmake)
set_tests_properties(package_consumer PROPERTIES TIMEOUT 300)
