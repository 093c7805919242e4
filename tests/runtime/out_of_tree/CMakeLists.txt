# A user's own component, built outside Footfall's tree against the installed package:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<footfall prefix> -DCMAKE_INSTALL_PREFIX=<footfall prefix>
#   cmake --build build && cmake --install build
# The library goes to <prefix>/lib/footfall/components, where the installed container finds
# it without FOOTFALL_COMPONENT_PATH (tests/system/test_installed_package.cpp does exactly this).
cmake_minimum_required(VERSION 3.22)
project(my_footfall_components LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(footfall REQUIRED)
add_library(my_footfall_components SHARED plan_doubler.cpp)
target_link_libraries(my_footfall_components PRIVATE footfall::runtime)
install(TARGETS my_footfall_components LIBRARY DESTINATION ${footfall_COMPONENT_INSTALL_DIR})
