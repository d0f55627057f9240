# SPDX-License-Identifier: GPL-2.0-or-later
# vservo's data: detector configs, motion files, sequence specs and the plot scripts the commands
# run. Installed under <prefix>/share/vservo; in the build tree, build/share/vservo links to the
# source tree. The binaries find either one beside themselves (src/apps/ShareDirectory.h).
set(VSERVO_DATA_FOLDERS config motions sequences)

set(VSERVO_BUILD_SHARE_DIR ${PROJECT_BINARY_DIR}/share/vservo)
file(MAKE_DIRECTORY ${VSERVO_BUILD_SHARE_DIR})
foreach(folder IN LISTS VSERVO_DATA_FOLDERS)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/data/${folder} ${VSERVO_BUILD_SHARE_DIR}/${folder} SYMBOLIC)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/${folder} DESTINATION ${CMAKE_INSTALL_DATADIR}/vservo)
endforeach()
# tools/plot holds what the commands run (src/apps/PlotScripts.cpp) and nothing else: the plot
# scripts and the module they import. The developer tools of tools/report stay in the source tree.
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/tools/plot ${VSERVO_BUILD_SHARE_DIR}/plot SYMBOLIC)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tools/plot DESTINATION ${CMAKE_INSTALL_DATADIR}/vservo
        FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
