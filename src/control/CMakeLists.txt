# The servo task and the robots it drives: vpServo point-feature tasks, the PA10 and a free
# camera behind one interface, delay prediction. Uses robot (kinematics, limits); knows nothing
# of images, detectors or the simulated scene.
file(GLOB VSERVO_control_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vservo_control STATIC ${VSERVO_control_SOURCES})
target_include_directories(vservo_control PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vservo_control PUBLIC vservo_thirdparty vservo_robot)
vservo_configure_target(vservo_control)
