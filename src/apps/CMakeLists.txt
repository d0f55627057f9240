# SPDX-License-Identifier: GPL-2.0-or-later
# The commands' shared parts (windows, plots, progress); not a module of the library.
add_library(vservo_cli STATIC PlotScripts.cpp ProgressLine.cpp TrackingArguments.cpp CameraArguments.cpp LoopChoices.cpp
                              DetectionWindow.cpp DisplayWindow.cpp ShareDirectory.cpp CsvReference.cpp
                              DesiredFeaturesFile.cpp ServoWindow.cpp ServoRequest.cpp
                              ServoScene.cpp)
target_include_directories(vservo_cli PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vservo_cli PUBLIC vservo_loop vservo_eval vservo_synth)
target_compile_definitions(vservo_cli PRIVATE VSERVO_PYTHON_EXECUTABLE="${VSERVO_PYTHON_EXECUTABLE}")
vservo_configure_target(vservo_cli)

# The subcommands live one per file: cmd_<name>.cpp.
file(GLOB VSERVO_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(vservo vservo_main.cpp ${VSERVO_COMMAND_SOURCES})
target_link_libraries(vservo PRIVATE vservo_cli)
vservo_configure_target(vservo)

# Per-marker closed-loop demos vservo-demo-<marker> (`vservo servo` with the demo's choices).
# A marker is listed once its detector is registered in features/DetectorFactory.cpp.
set(VSERVO_DEMO_MARKERS color thinline thickline texture apriltag)
foreach(marker IN LISTS VSERVO_DEMO_MARKERS)
  add_executable(vservo-demo-${marker} demo_servo.cpp cmd_servo.cpp)
  target_compile_definitions(vservo-demo-${marker} PRIVATE VSERVO_DEMO_MARKER="${marker}")
  target_link_libraries(vservo-demo-${marker} PRIVATE vservo_cli)
  vservo_configure_target(vservo-demo-${marker})
endforeach()

# Installed to <prefix>/bin; they find their data in <prefix>/share/vservo (ShareDirectory.h).
list(TRANSFORM VSERVO_DEMO_MARKERS PREPEND vservo-demo- OUTPUT_VARIABLE demo_targets)
install(TARGETS vservo ${demo_targets} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
