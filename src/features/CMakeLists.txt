# Sources are listed by glob so each new file of this module is one file, not two edits.
file(GLOB VSERVO_features_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vservo_features STATIC ${VSERVO_features_SOURCES})
target_include_directories(vservo_features PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vservo_features PUBLIC vservo_thirdparty)
# The AprilTag families that Debian's ViSP build leaves out come from the apriltag library.
target_link_libraries(vservo_features PRIVATE apriltag::apriltag)
vservo_configure_target(vservo_features)
