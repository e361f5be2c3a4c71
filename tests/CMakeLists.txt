find_package(GTest REQUIRED)

# throwkit_test(NAME SOURCES...): a GoogleTest program registered with CTest.
function(throwkit_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE throwkit throwkit_warnings GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    THROWKIT_SHARE_DIR="${PROJECT_SOURCE_DIR}/share"
    THROWKIT_BIN_DIR="${PROJECT_BINARY_DIR}/bin"
    THROWKIT_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
endfunction()

# throwkit_cli_test(NAME SCRIPT): a bash script run with the build's bin/ and share/ dirs.
function(throwkit_cli_test name script)
  add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}
           ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR}/share)
endfunction()

throwkit_test(test_cli test_cli.cpp)
target_link_libraries(test_cli PRIVATE throwkit_cli)
throwkit_test(test_tkb test_tkb.cpp)
throwkit_test(test_tkb_write test_tkb_write.cpp)
throwkit_test(test_checksums test_checksums.cpp)
throwkit_test(test_atomic_file test_atomic_file.cpp)
throwkit_test(test_shared_pieces test_shared_pieces.cpp)
throwkit_test(test_array_rows test_array_rows.cpp)
# Test-only writer of sample .tkb files for the CLI and fuzz tests (output in bin/).
add_executable(make_sample_tkb make_sample_tkb.cpp)
target_link_libraries(make_sample_tkb PRIVATE throwkit throwkit_warnings)
throwkit_cli_test(cli_tk_tools cli_tk_tools.sh)
# One schema per .tkb kind: the writer/reader checks, and docs/FORMAT.md's generated tables
# (scripts/regen-format.sh rewrites them).
throwkit_test(test_schema test_schema.cpp)
add_executable(gen_format_tables gen_format_tables.cpp)
target_link_libraries(gen_format_tables PRIVATE throwkit throwkit_warnings)
add_test(NAME format_tables COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/format_tables.sh
         ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
# Golden CLI outputs compared byte for byte (TK_REGEN=1 ctest -R golden rewrites them).
add_test(NAME golden COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/golden/run_golden.sh
         ${PROJECT_BINARY_DIR}/bin ${CMAKE_CURRENT_SOURCE_DIR}/golden)
# libFuzzer target for the .tkb reader. The main build may use g++, so clang++ is invoked
# directly on the few sources the reader needs; skipped when clang++ cannot link -fsanitize=fuzzer.
find_program(THROWKIT_CLANGXX NAMES clang++ clang++-14)
if(THROWKIT_CLANGXX)
  set(probe ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe.cpp)
  file(WRITE ${probe} "#include <cstdint>\n#include <cstddef>\nextern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n")
  execute_process(COMMAND ${THROWKIT_CLANGXX} -fsanitize=fuzzer,address,undefined ${probe}
                          -o ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe
                  RESULT_VARIABLE fuzz_probe_rc OUTPUT_QUIET ERROR_QUIET)
  if(fuzz_probe_rc EQUAL 0)
    get_target_property(eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
    set(fuzz_out ${PROJECT_BINARY_DIR}/bin/fuzz_tkb_reader)
    set(fuzz_srcs ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_tkb_reader.cpp
        ${PROJECT_SOURCE_DIR}/lib/src/io/tkb.cpp ${PROJECT_SOURCE_DIR}/lib/src/io/crc32c.cpp
        ${PROJECT_SOURCE_DIR}/lib/src/io/atomic_file.cpp ${PROJECT_SOURCE_DIR}/lib/src/io/output_set.cpp
        ${PROJECT_SOURCE_DIR}/lib/src/core/interrupt.cpp
        ${PROJECT_SOURCE_DIR}/lib/src/core/parse_number.cpp ${PROJECT_SOURCE_DIR}/lib/src/core/format.cpp)
    set(fuzz_hdrs ${PROJECT_SOURCE_DIR}/lib/throwkit/io/tkb.hpp ${PROJECT_SOURCE_DIR}/lib/throwkit/io/crc32c.hpp
        ${PROJECT_SOURCE_DIR}/lib/throwkit/io/atomic_file.hpp ${PROJECT_SOURCE_DIR}/lib/throwkit/io/output_set.hpp
        ${PROJECT_SOURCE_DIR}/lib/throwkit/core/interrupt.hpp
        ${PROJECT_SOURCE_DIR}/lib/throwkit/core/error.hpp ${PROJECT_SOURCE_DIR}/lib/throwkit/core/parse_number.hpp
        ${PROJECT_SOURCE_DIR}/lib/throwkit/core/format.hpp)
    add_custom_command(OUTPUT ${fuzz_out}
      COMMAND ${THROWKIT_CLANGXX} -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined
              -fno-sanitize-recover=undefined -I${PROJECT_SOURCE_DIR}/lib "-I$<JOIN:${eigen_inc},;-I>"
              ${fuzz_srcs} -o ${fuzz_out}
      DEPENDS ${fuzz_srcs} ${fuzz_hdrs}
      COMMAND_EXPAND_LISTS
      COMMENT "Building libFuzzer target fuzz_tkb_reader with ${THROWKIT_CLANGXX}")
    add_custom_target(fuzz_tkb_reader ALL DEPENDS ${fuzz_out})
    add_test(NAME fuzz_tkb_reader COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzz_tkb.sh
             ${PROJECT_BINARY_DIR}/bin 15)
  else()
    message(STATUS "clang++ cannot link -fsanitize=fuzzer: fuzz_tkb_reader skipped")
  endif()
endif()
throwkit_test(test_flight test_flight.cpp)
throwkit_test(test_brt test_brt.cpp)
throwkit_cli_test(cli_brt_gen cli_brt_gen.sh)
throwkit_test(test_robot test_robot.cpp)
throwkit_test(test_kinematics test_kinematics.cpp)
# LP: GLPK is an independent reference for these two tests only.
find_library(GLPK_LIBRARY glpk REQUIRED)
throwkit_test(test_lp_simplex test_lp_simplex.cpp)
target_link_libraries(test_lp_simplex PRIVATE ${GLPK_LIBRARY})
throwkit_test(test_velocity_lp test_velocity_lp.cpp)
target_link_libraries(test_velocity_lp PRIVATE ${GLPK_LIBRARY})
throwkit_test(test_bottle test_bottle.cpp)
throwkit_cli_test(cli_bottle_sim cli_bottle_sim.sh)
throwkit_test(test_flip_problem test_flip_problem.cpp)
throwkit_test(test_flip_solve test_flip_solve.cpp)
throwkit_cli_test(cli_flip_solve cli_flip_solve.sh)
throwkit_cli_test(cli_flip_grid_shard cli_flip_grid_shard.sh)

# hedgehog-build: chain, key grid, speed LP dual, build and CLI
throwkit_test(test_revolute_chain test_revolute_chain.cpp)
throwkit_test(test_hedgehog_grid test_hedgehog_grid.cpp)
throwkit_test(test_speed_dual test_speed_dual.cpp)
throwkit_test(test_query test_query.cpp)
throwkit_test(test_hedgehog_build test_hedgehog_build.cpp)
throwkit_cli_test(cli_hedgehog_build cli_hedgehog_build.sh)
# The FR3 (issue 12) through hedgehog-build and flip-solve, by path.
throwkit_cli_test(cli_fr3_pipeline cli_fr3_pipeline.sh)
throwkit_cli_test(cli_robot_names cli_robot_names.sh)

# The Slurm recipe on a real single-node Slurm (issue 12): starts daemons as root, so it runs
# only with THROWKIT_SLURM_TEST=1 in the environment (.ci/run sets it); otherwise CTest reports it
# as skipped (exit 77).
throwkit_cli_test(slurm_hedgehog slurm_hedgehog.sh)
set_tests_properties(slurm_hedgehog PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)

# throw-traj (issue 10)
throwkit_test(test_trajectory test_trajectory.cpp)
throwkit_test(test_limit_scale test_limit_scale.cpp)
throwkit_test(test_tip_motion test_tip_motion.cpp)
add_executable(make_throwset make_throwset.cpp)
target_link_libraries(make_throwset PRIVATE throwkit throwkit_warnings)
throwkit_cli_test(cli_throw_traj cli_throw_traj.sh)
throwkit_cli_test(cli_throw_plan cli_throw_plan.sh)
# throw-sim: MuJoCo set-up checks and throws in the physics engine.
throwkit_test(test_scene test_scene.cpp)
throwkit_test(test_sim test_sim.cpp)
throwkit_cli_test(cli_throw_sim cli_throw_sim.sh)

# Every tool: --help / --version and the one-line usage errors in the shared wording.
throwkit_cli_test(cli_common cli_common.sh)
throwkit_cli_test(cli_hardening cli_hardening.sh)
set_tests_properties(cli_hardening PROPERTIES TIMEOUT 300)
# 200 cases per tool (97 s alone on 2 cores); under the sanitizers, which run each tool several
# times slower, 60 (the same generator and seed, fewer cases).
if(THROWKIT_SANITIZE)
  set(property_cases 60)
else()
  set(property_cases 200)
endif()
add_test(NAME cli_property COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_property.sh
         ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR}/share ${property_cases})
set_tests_properties(cli_property PROPERTIES TIMEOUT 400)
# The plot scripts: usage, output and input checks, and a real PNG from each (needs gnuplot).
add_test(NAME cli_plot_scripts COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_plot_scripts.sh
         ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR}/share ${PROJECT_SOURCE_DIR}/scripts)
# Progress bars on a terminal only (a pseudo-terminal from `script`), one shared implementation.
throwkit_cli_test(cli_progress cli_progress.sh)
set_tests_properties(cli_progress PROPERTIES TIMEOUT 600)
# The installed tree (issue 13): cmake --install into a temporary prefix, a downstream project
# with find_package(throwkit) and with pkg-config, man pages, bash completion.
add_test(NAME install_tree COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_tree.sh ${PROJECT_BINARY_DIR}
         ${PROJECT_SOURCE_DIR})
set_tests_properties(install_tree PROPERTIES TIMEOUT 400)
# Every tool: the one exit-status rule (README "Exit status").
throwkit_cli_test(cli_exit_status cli_exit_status.sh)

if(THROWKIT_BENCHMARKS)
  find_package(benchmark REQUIRED)
  # throwkit_bench(NAME SOURCES...): a Google Benchmark program (not run by CTest).
  function(throwkit_bench name)
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE throwkit throwkit_warnings benchmark::benchmark benchmark::benchmark_main)
  endfunction()
  throwkit_bench(bench_kinematics bench/bench_kinematics.cpp)
  throwkit_bench(bench_tkb bench/bench_tkb.cpp)
  throwkit_bench(bench_lp bench/bench_lp.cpp)
  throwkit_bench(bench_trajectory bench/bench_trajectory.cpp)
endif()

# The library's area stack (docs/LIBRARY.md) and that the check can fail.
add_test(NAME check_layers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layers_test.sh)
throwkit_cli_test(cli_hedgehog_query cli_hedgehog_query.sh)
throwkit_cli_test(cli_query_shard cli_query_shard.sh)
throwkit_cli_test(cli_sim_shard cli_sim_shard.sh)
