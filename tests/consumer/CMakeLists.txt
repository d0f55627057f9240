# A separate project that uses an installed vservo the way a user's would (ctest package_consumer,
# driven by tests/PackageConsumer.cmake): find_package, link vservo::features, run a detector.
cmake_minimum_required(VERSION 3.25)
project(vservo_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(vservo REQUIRED)
message(STATUS "vservo ${vservo_VERSION} from ${vservo_DIR}")

add_executable(vservo_consumer main.cpp)
target_link_libraries(vservo_consumer PRIVATE vservo::features)
