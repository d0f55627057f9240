# SPDX-License-Identifier: GPL-2.0-or-later
# Builds ibvs_free_camera against an installed vservo (<prefix>/share/vservo/examples/ibvs_free_camera):
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<prefix> && cmake --build build && build/ibvs_free_camera
cmake_minimum_required(VERSION 3.22)
project(ibvs_free_camera LANGUAGES CXX)

find_package(vservo 0.2 REQUIRED COMPONENTS features sim)

add_executable(ibvs_free_camera ibvs_free_camera.cpp)
target_link_libraries(ibvs_free_camera PRIVATE vservo::features vservo::sim)
