# One executable per file; each parses options, calls libthrowkit, maps results to exit codes.
# The command-line layer (getopt wrapper, parsers, option groups) lives only here, in cli/.
add_library(throwkit_cli STATIC cli/getopt.cpp cli/option_groups.cpp cli/option_parser.cpp cli/parse.cpp
            cli/run_tool.cpp cli/finite.cpp cli/streams.cpp cli/file_kinds.cpp
            cli/row_formats.cpp cli/scene_options.cpp)
target_include_directories(throwkit_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(throwkit_cli PUBLIC throwkit PRIVATE throwkit_warnings)

function(throwkit_tool name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE throwkit_cli throwkit throwkit_warnings)
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  # Every tool gets a man page and bash completion (cmake/install_extras.cmake).
  set_property(GLOBAL APPEND PROPERTY THROWKIT_TOOLS ${name})
endfunction()

throwkit_tool(brt-gen)
throwkit_tool(tk-info)
throwkit_tool(tk-dump)
throwkit_tool(bottle-sim)
throwkit_tool(flip-solve)
throwkit_tool(hedgehog-build)
throwkit_tool(hedgehog-query)
throwkit_tool(throw-traj)
throwkit_tool(throw-sim)
throwkit_tool(throw-plan)
