# SPDX-License-Identifier: GPL-2.0-or-later
# A separate project that uses an installed vservo the way a user's would (ctest package_consumer,
# driven by tests/PackageConsumer.cmake): find_package with components, one program linking only
# vservo::features (a detector and the default camera), one linking the umbrella vservo::vservo.
cmake_minimum_required(VERSION 3.22)
project(vservo_consumer LANGUAGES CXX)

find_package(vservo 0.2 REQUIRED COMPONENTS features control)
message(STATUS "vservo ${vservo_VERSION} from ${vservo_DIR}")

add_executable(vservo_consumer main.cpp)
target_link_libraries(vservo_consumer PRIVATE vservo::features)

add_executable(vservo_umbrella_consumer umbrella.cpp)
target_link_libraries(vservo_umbrella_consumer PRIVATE vservo::vservo)
