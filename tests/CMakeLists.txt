include(GoogleTest)

# One test binary; each file test_<topic>.cpp holds the tests of one topic.
file(GLOB VSERVO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(vservo_tests ${VSERVO_TEST_SOURCES})
target_link_libraries(vservo_tests PRIVATE vservo_sim vservo_features vservo_robot vservo_cli GTest::gtest_main)
target_include_directories(vservo_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(vservo_tests PRIVATE
  VSERVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VSERVO_VSERVO_BINARY="$<TARGET_FILE:vservo>")
add_dependencies(vservo_tests vservo)
vservo_configure_target(vservo_tests)
gtest_discover_tests(vservo_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The report generator and checker (Python, Debian's interpreter).
add_test(NAME report_tools
  COMMAND ${VSERVO_PYTHON} -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/report -p "test_*.py")

add_subdirectory(fuzz)
