# Sources are listed by glob so each new file of this module is one file, not two edits.
file(GLOB VSERVO_sim_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vservo_sim STATIC ${VSERVO_sim_SOURCES})
target_include_directories(vservo_sim PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vservo_sim PUBLIC vservo_thirdparty vservo_features vservo_robot vservo_control)
# The AprilTag marker artwork is drawn from the apriltag library's tag36h11 family.
target_link_libraries(vservo_sim PRIVATE apriltag::apriltag apriltag::apriltag-utils ZLIB::ZLIB)
vservo_configure_target(vservo_sim)
