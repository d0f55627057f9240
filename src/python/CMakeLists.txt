# SPDX-License-Identifier: GPL-2.0-or-later
# The Python package `vservo` (pybind11): the compiled module _vservo beside vservo/__init__.py,
# put together in <build>/python/vservo so that PYTHONPATH=<build>/python imports it, and
# installed into <prefix>/lib/python3/dist-packages/vservo. Not a module of the library: like
# src/apps it sits on top of every module.
pybind11_add_module(vservo_python MODULE Module.cpp NumpyImage.cpp DetectionBindings.cpp RobotBindings.cpp
                                         RenderingBindings.cpp ServoBindings.cpp)
set_target_properties(vservo_python PROPERTIES OUTPUT_NAME _vservo
                                               LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/vservo)
target_link_libraries(vservo_python PRIVATE vservo_cli)
vservo_configure_target(vservo_python)

set(VSERVO_PYTHON_FILES __init__.py __init__.pyi py.typed)
foreach(file IN LISTS VSERVO_PYTHON_FILES)
  configure_file(vservo/${file} ${PROJECT_BINARY_DIR}/python/vservo/${file} COPYONLY)
endforeach()

# Debian's layout for every interpreter version: <prefix>/lib/python3/dist-packages.
set(VSERVO_PYTHON_INSTALL_DIR lib/python3/dist-packages/vservo)
install(TARGETS vservo_python LIBRARY DESTINATION ${VSERVO_PYTHON_INSTALL_DIR})
# Installed, the module of a shared build finds the libraries in <prefix>/<libdir>.
if(BUILD_SHARED_LIBS)
  file(RELATIVE_PATH python_to_lib /${VSERVO_PYTHON_INSTALL_DIR} /${CMAKE_INSTALL_LIBDIR})
  set_target_properties(vservo_python PROPERTIES INSTALL_RPATH "$ORIGIN/${python_to_lib}")
endif()
list(TRANSFORM VSERVO_PYTHON_FILES PREPEND vservo/)
install(FILES ${VSERVO_PYTHON_FILES} DESTINATION ${VSERVO_PYTHON_INSTALL_DIR})
