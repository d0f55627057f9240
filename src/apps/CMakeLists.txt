add_library(vservo_cli STATIC CommandLine.cpp PlotScripts.cpp TrackingArguments.cpp)
target_include_directories(vservo_cli PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vservo_cli PUBLIC vservo_sim)
target_compile_definitions(vservo_cli PRIVATE VSERVO_PYTHON="${VSERVO_PYTHON}"
                                              VSERVO_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")
vservo_configure_target(vservo_cli)

# The subcommands live one per file: cmd_<name>.cpp.
file(GLOB VSERVO_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(vservo vservo_main.cpp ${VSERVO_COMMAND_SOURCES})
target_link_libraries(vservo PRIVATE vservo_cli vservo_sim vservo_features vservo_robot)
vservo_configure_target(vservo)
