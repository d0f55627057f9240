# Sources are listed by glob so each new file of this module is one file, not two edits.
file(GLOB VSERVO_robot_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vservo_robot STATIC ${VSERVO_robot_SOURCES})
target_include_directories(vservo_robot PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vservo_robot PUBLIC vservo_thirdparty)
vservo_configure_target(vservo_robot)
