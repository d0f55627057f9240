# SPDX-License-Identifier: GPL-2.0-or-later
# Builds detect_marker against an installed vservo (<prefix>/share/vservo/examples/detect_marker):
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<prefix> && cmake --build build && build/detect_marker
cmake_minimum_required(VERSION 3.22)
project(detect_marker LANGUAGES CXX)

find_package(vservo 0.2 REQUIRED COMPONENTS features sim)

add_executable(detect_marker detect_marker.cpp)
target_link_libraries(detect_marker PRIVATE vservo::features vservo::sim)
