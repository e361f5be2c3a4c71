# libthrowkit: every numeric core and file format; tools are thin wrappers around it.
# Sources are grouped in areas stacked as the pipeline (docs/LIBRARY.md); an area includes only
# the areas below it, which tests/check_layers.sh enforces.
configure_file(throwkit/core/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/throwkit/core/version.hpp @ONLY)

add_library(throwkit SHARED
  # core
  src/core/format.cpp
  src/core/grid_axis.cpp
  src/core/interrupt.cpp
  src/core/parse_number.cpp
  src/core/progress.cpp
  src/core/thread_pool.cpp
  src/core/utf8.cpp
  # io
  src/io/array_rows.cpp
  src/io/atomic_file.cpp
  src/io/crc32c.cpp
  src/io/header_json.cpp
  src/io/json_text.cpp
  src/io/npy.cpp
  src/io/provenance.cpp
  src/io/schema.cpp
  src/io/output_set.cpp
  src/io/row_writer.cpp
  src/io/sha256.cpp
  src/io/tkb.cpp
  # robot
  src/robot/joint_mesh.cpp
  src/robot/kinematics.cpp
  src/robot/limit_scale.cpp
  src/robot/limits_profile.cpp
  src/robot/revolute_chain.cpp
  src/robot/ready_pose.cpp
  src/robot/robot.cpp
  src/robot/robot_provenance.cpp
  src/robot/share_dir.cpp
  src/robot/tip_motion.cpp
  # scene
  src/scene/arm_shapes.cpp
  src/scene/motion_clearance.cpp
  src/scene/scene.cpp
  src/scene/scene_meta.cpp
  src/scene/shapes.cpp
  # lp
  src/lp/farkas.cpp
  src/lp/lp_simplex.cpp
  src/lp/speed_dual.cpp
  src/lp/velocity_lp.cpp
  # flight
  src/flight/flight.cpp
  src/flight/flight_time.cpp
  src/flight/throw_plane.cpp
  # brt
  src/brt/brt.cpp
  src/brt/brt_file.cpp
  src/brt/brt_schema.cpp
  # hedgehog
  src/hedgehog/hedgehog_build.cpp
  src/hedgehog/hedgehog_file.cpp
  src/hedgehog/hedgehog_grid.cpp
  src/hedgehog/hedgehog_schema.cpp
  src/hedgehog/mesh_shard.cpp
  # query
  src/query/brt_index.cpp
  src/query/match.cpp
  src/query/query_setup.cpp
  src/query/target_list.cpp
  src/query/throw_checker.cpp
  src/query/throw_query.cpp
  src/query/throw_solver.cpp
  src/query/throw_table.cpp
  src/query/throwset.cpp
  # flip
  src/flip/bottle_axis.cpp
  src/flip/bottle_landing.cpp
  src/flip/bottle_model.cpp
  src/flip/bottle_sim.cpp
  src/flip/flip_problem.cpp
  src/flip/flip_solve.cpp
  src/flip/flipset.cpp
  src/flip/flipset_schema.cpp
  # trajectory
  src/trajectory/cartesian_certificate.cpp
  src/trajectory/peak_search.cpp
  src/trajectory/hand_roll.cpp
  src/trajectory/release_acceleration.cpp
  src/trajectory/jerk_profile.cpp
  src/trajectory/throw_trajectory.cpp
  src/trajectory/throw_selection.cpp
  src/trajectory/release_input.cpp
  src/trajectory/trajectory_csv.cpp
  src/trajectory/trajectory_file.cpp
  src/trajectory/trajectory_schema.cpp
  # plan
  src/plan/throw_plan.cpp
  # sim
  src/sim/flip_targets.cpp
  src/sim/mjcf_scene.cpp
  src/sim/sim_batch.cpp
  src/sim/sim_model.cpp
  src/sim/sim_rows.cpp
  src/sim/simresult_file.cpp
  src/sim/simresult_schema.cpp
  src/sim/throw_sim.cpp
  src/sim/trajectory_check.cpp
)
target_include_directories(throwkit PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  ${orocos_kdl_INCLUDE_DIRS}
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(throwkit
  PUBLIC Eigen3::Eigen ${orocos_kdl_LIBRARIES} Threads::Threads
  PRIVATE PkgConfig::URDFDOM throwkit_mujoco throwkit_warnings)
# Where the shipped robot models live when running from the build tree vs. installed.
target_compile_definitions(throwkit PRIVATE
  THROWKIT_SOURCE_SHARE_DIR="${PROJECT_SOURCE_DIR}/share"
  THROWKIT_INSTALL_SHARE_DIR="${CMAKE_INSTALL_FULL_DATADIR}/throwkit")
# A versioned shared library: libthrowkit.so -> libthrowkit.so.MAJOR.MINOR (the soname; 0.x
# releases may change the ABI in every minor) -> libthrowkit.so.VERSION.
set_target_properties(throwkit PROPERTIES VERSION ${PROJECT_VERSION}
                                          SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
add_library(throwkit::throwkit ALIAS throwkit)
install(TARGETS throwkit EXPORT throwkitTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# Public headers: include/throwkit/<area>/<concept>.hpp, and the generated version header.
install(DIRECTORY throwkit/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/throwkit FILES_MATCHING PATTERN "*.hpp")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/throwkit/core/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/throwkit/core)
