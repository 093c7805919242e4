# A user's own component, built outside Footfall's tree against its build-tree package:
#   cmake -S . -B build -Dfootfall_DIR=<footfall build dir> && cmake --build build
cmake_minimum_required(VERSION 3.22)
project(my_footfall_components LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(footfall REQUIRED)
add_library(my_footfall_components SHARED plan_doubler.cpp)
target_link_libraries(my_footfall_components PRIVATE footfall::footfall_runtime)
