# One executable per file; each parses options, calls libthrowkit, maps results to exit codes.
function(throwkit_tool name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE throwkit throwkit_warnings)
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

throwkit_tool(brt-gen)
throwkit_tool(tk-info)
throwkit_tool(tk-dump)
throwkit_tool(bottle-sim)
throwkit_tool(flip-solve)
throwkit_tool(hedgehog-build)
