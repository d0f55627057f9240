# SPDX-License-Identifier: GPL-2.0-or-later
# Builds pa10_closed_loop against an installed vservo (<prefix>/share/vservo/examples/pa10_closed_loop):
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<prefix> && cmake --build build && build/pa10_closed_loop
cmake_minimum_required(VERSION 3.22)
project(pa10_closed_loop LANGUAGES CXX)

find_package(vservo 0.2 REQUIRED COMPONENTS features sim loop)

add_executable(pa10_closed_loop pa10_closed_loop.cpp)
target_link_libraries(pa10_closed_loop PRIVATE vservo::features vservo::sim vservo::loop)
# The default motion file: the installed data (vservo_SHARE_DIR, from the package).
target_compile_definitions(pa10_closed_loop PRIVATE VSERVO_EXAMPLE_DATA_DIR="${vservo_SHARE_DIR}")
