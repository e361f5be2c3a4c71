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

if(THROWKIT_BENCHMARKS)
  find_package(benchmark REQUIRED)
  # throwkit_bench(NAME SOURCES...): a Google Benchmark program (not run by CTest).
  function(throwkit_bench name)
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE throwkit throwkit_warnings benchmark::benchmark benchmark::benchmark_main)
  endfunction()
endif()
