# SPDX-License-Identifier: GPL-2.0-or-later
# Builds viper850_closed_loop against an installed vservo (<prefix>/share/vservo/examples/viper850_closed_loop):
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<prefix> && cmake --build build && build/viper850_closed_loop MOTION_FILE
cmake_minimum_required(VERSION 3.22)
project(viper850_closed_loop LANGUAGES CXX)

find_package(vservo 0.2 REQUIRED COMPONENTS features sim loop)

add_executable(viper850_closed_loop viper850_closed_loop.cpp)
target_link_libraries(viper850_closed_loop PRIVATE vservo::features vservo::sim vservo::loop)
