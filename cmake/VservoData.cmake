# vservo's data: detector configs, motion files, sequence specs and the plot scripts the commands
# run. Installed under <prefix>/share/vservo; in the build tree, build/share/vservo links to the
# source tree. The binaries find either one beside themselves (src/apps/ShareDirectory.h).
set(VSERVO_DATA_FOLDERS config motions sequences)
# The scripts `run_plot_script` calls (src/apps/cmd_*.cpp) and the module they import.
set(VSERVO_PLOT_SCRIPTS plot_eval.py plot_sensitivity.py plot_servo.py plot_sweep.py plot_tracking.py vservo_csv.py)

set(VSERVO_BUILD_SHARE_DIR ${PROJECT_BINARY_DIR}/share/vservo)
file(MAKE_DIRECTORY ${VSERVO_BUILD_SHARE_DIR})
foreach(folder IN LISTS VSERVO_DATA_FOLDERS)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/data/${folder} ${VSERVO_BUILD_SHARE_DIR}/${folder} SYMBOLIC)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/${folder} DESTINATION ${CMAKE_INSTALL_DATADIR}/vservo)
endforeach()
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/tools ${VSERVO_BUILD_SHARE_DIR}/tools SYMBOLIC)
list(TRANSFORM VSERVO_PLOT_SCRIPTS PREPEND ${PROJECT_SOURCE_DIR}/tools/ OUTPUT_VARIABLE plot_script_files)
install(FILES ${plot_script_files} DESTINATION ${CMAKE_INSTALL_DATADIR}/vservo/tools)
