# A tiny project outside throwkit that uses the installed library through find_package
# (tests/install_tree.sh configures, builds and runs it against a temporary prefix).
cmake_minimum_required(VERSION 3.16)
project(throwkit_downstream LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(throwkit 0.1 REQUIRED)
add_executable(downstream main.cpp)
target_link_libraries(downstream PRIVATE throwkit::throwkit)
