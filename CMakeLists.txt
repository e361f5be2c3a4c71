cmake_minimum_required(VERSION 3.16)
project(throwkit VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(THROWKIT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(THROWKIT_BENCHMARKS "Build the Google Benchmark programs" ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

# One warnings target every throwkit target links.
add_library(throwkit_warnings INTERFACE)
target_compile_options(throwkit_warnings INTERFACE -Wall -Wextra -Wshadow -Wnon-virtual-dtor)
if(THROWKIT_SANITIZE)
  target_compile_options(throwkit_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                     -fno-sanitize-recover=undefined)
  target_link_options(throwkit_warnings INTERFACE -fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(orocos_kdl REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
find_package(Threads REQUIRED)
# MuJoCo (Debian libmujoco-dev), the sim area's physics engine. Found by header and library: the
# package's CMake config names /usr/include/libqhull_r, which exists only with libqhull-dev.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY mujoco)
if(NOT MUJOCO_INCLUDE_DIR OR NOT MUJOCO_LIBRARY)
  message(FATAL_ERROR "MuJoCo not found: install libmujoco-dev (scripts/install-deps.sh)")
endif()
add_library(throwkit_mujoco INTERFACE)
target_include_directories(throwkit_mujoco INTERFACE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(throwkit_mujoco INTERFACE ${MUJOCO_LIBRARY})

include(GNUInstallDirs)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

add_subdirectory(lib)
add_subdirectory(tools)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

install(DIRECTORY share/ DESTINATION ${CMAKE_INSTALL_DATADIR}/throwkit)
# find_package(throwkit) and pkg-config, man pages, bash completion, docs and scripts.
include(cmake/install_extras.cmake)
