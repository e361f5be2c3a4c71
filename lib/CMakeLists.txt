# libthrowkit: every numeric core and file format; tools are thin wrappers around it.
configure_file(throwkit/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/throwkit/version.hpp @ONLY)

add_library(throwkit SHARED
  src/cli.cpp
  src/tkb.cpp
  src/crc32c.cpp
  src/atomic_file.cpp
  src/interrupt.cpp
  src/sha256.cpp
  src/npy.cpp
  src/flight.cpp
  src/brt.cpp
  src/robot.cpp
  src/limits_profile.cpp
  src/share_dir.cpp
  src/kinematics.cpp
  src/bottle_model.cpp
  src/bottle_sim.cpp
  src/bottle_landing.cpp
  src/lp_simplex.cpp
  src/velocity_lp.cpp
  src/flip_problem.cpp
  src/flip_solve.cpp
  src/flipset.cpp
  src/revolute_chain.cpp
  src/joint_mesh.cpp
  src/hedgehog_grid.cpp
  src/speed_dual.cpp
  src/progress.cpp
  src/hedgehog_build.cpp
  src/hedgehog_file.cpp
)
target_include_directories(throwkit PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(throwkit
  PUBLIC Eigen3::Eigen ${orocos_kdl_LIBRARIES} Threads::Threads
  PRIVATE PkgConfig::URDFDOM throwkit_warnings)
# Where the shipped robot models live when running from the build tree vs. installed.
target_compile_definitions(throwkit PRIVATE
  THROWKIT_SOURCE_SHARE_DIR="${PROJECT_SOURCE_DIR}/share"
  THROWKIT_INSTALL_SHARE_DIR="${CMAKE_INSTALL_FULL_DATADIR}/throwkit")
install(TARGETS throwkit LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
