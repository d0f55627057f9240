# SPDX-License-Identifier: GPL-2.0-or-later
# Every dependency is a Debian 12 package (see the `deps` target of the top-level Makefile).
# The same lists are looked up again by an installed vservo's vservoConfig.cmake (cmake/vservoConfig.cmake.in).
set(VSERVO_VISP_COMPONENTS visp_core visp_vision visp_vs visp_robot visp_detection visp_io visp_gui visp_imgproc)
set(VSERVO_OPENCV_COMPONENTS core imgproc imgcodecs videoio features2d calib3d flann video)
find_package(VISP REQUIRED COMPONENTS ${VSERVO_VISP_COMPONENTS})
find_package(OpenCV REQUIRED COMPONENTS ${VSERVO_OPENCV_COMPONENTS})
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(apriltag REQUIRED CONFIG)  # Debian's libapriltag-dev: /usr/share/apriltag/cmake
find_package(ZLIB REQUIRED)  # the CRC of the PNG text chunk that tags vservo's images
if(VSERVO_TESTS)
  find_package(GTest REQUIRED)
endif()
if(VSERVO_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# Debian's interpreter carries Debian's matplotlib; a python3 earlier on PATH may not.
find_program(VSERVO_PYTHON_EXECUTABLE NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT VSERVO_PYTHON_EXECUTABLE)
  message(FATAL_ERROR "/usr/bin/python3 not found: install python3-matplotlib (make deps)")
endif()

# The Python package (src/python) for that interpreter: on when pybind11 is installed. An
# extension built with the sanitizers cannot load into an interpreter built without them.
set(PYTHON_EXECUTABLE ${VSERVO_PYTHON_EXECUTABLE})
find_package(pybind11 CONFIG QUIET)
include(CMakeDependentOption)
cmake_dependent_option(VSERVO_PYTHON "Build the Python package vservo (src/python; needs pybind11-dev, python3-dev)"
                       ${pybind11_FOUND} "VSERVO_APPS;NOT VSERVO_SANITIZE" OFF)
if(VSERVO_PYTHON AND NOT pybind11_FOUND)
  message(FATAL_ERROR "VSERVO_PYTHON=ON needs pybind11 for ${VSERVO_PYTHON_EXECUTABLE}: install pybind11-dev and "
                      "python3-dev (make deps)")
endif()

# ViSP's include directories are marked SYSTEM so its headers do not trip our -Werror. Installed,
# vservo::thirdparty names only the imported targets (visp_*, opencv_*, Eigen3::Eigen), which
# carry their own include directories: no path of this machine goes into the export.
add_library(vservo_thirdparty INTERFACE)
set_target_properties(vservo_thirdparty PROPERTIES EXPORT_NAME thirdparty)
target_include_directories(vservo_thirdparty SYSTEM INTERFACE "$<BUILD_INTERFACE:${VISP_INCLUDE_DIRS};${OpenCV_INCLUDE_DIRS}>")
target_link_libraries(vservo_thirdparty INTERFACE ${VISP_LIBRARIES} ${OpenCV_LIBS} Eigen3::Eigen)
