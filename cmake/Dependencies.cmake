# Every dependency is a Debian 12 package (see the `deps` target of the top-level Makefile).
find_package(VISP REQUIRED COMPONENTS visp_core visp_vision visp_vs visp_robot visp_detection visp_io visp_gui visp_imgproc)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio features2d calib3d flann video)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(apriltag REQUIRED CONFIG PATHS /usr/share/apriltag/cmake)
find_package(ZLIB REQUIRED)  # the CRC of the PNG text chunk that tags vservo's images
if(VSERVO_TESTS)
  find_package(GTest REQUIRED)
endif()
if(VSERVO_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# Debian's interpreter carries Debian's matplotlib; a python3 earlier on PATH may not.
find_program(VSERVO_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT VSERVO_PYTHON)
  message(FATAL_ERROR "/usr/bin/python3 not found: install python3-matplotlib (make deps)")
endif()

# ViSP's include directories are marked SYSTEM so its headers do not trip our -Werror.
add_library(vservo_thirdparty INTERFACE)
target_include_directories(vservo_thirdparty SYSTEM INTERFACE ${VISP_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(vservo_thirdparty INTERFACE ${VISP_LIBRARIES} ${OpenCV_LIBS} Eigen3::Eigen)
