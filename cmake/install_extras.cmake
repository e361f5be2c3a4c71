# What `make install` / `cmake --install` puts beside the tools, the library and its headers:
#   lib/cmake/throwkit/   throwkitConfig.cmake, its version file, the exported targets
#   lib/pkgconfig/        throwkit.pc
#   share/man/man1/       one page per tool, generated from the built tool's --help at build time
#   share/bash-completion/completions/TOOL   one completion script for every tool
#   share/doc/throwkit/   README, LICENSE, CITATION.cff, docs/
#   share/throwkit/scripts/   the plot scripts and the dataset makefile (data.mk)
include(CMakePackageConfigHelpers)

set(THROWKIT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/throwkit)
install(EXPORT throwkitTargets NAMESPACE throwkit:: DESTINATION ${THROWKIT_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/throwkitConfig.cmake.in
  ${PROJECT_BINARY_DIR}/throwkitConfig.cmake
  INSTALL_DESTINATION ${THROWKIT_CMAKE_DIR}
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR)
# 0.x: a newer minor may break the API, so only the same major.minor is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/throwkitConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/throwkitConfig.cmake ${PROJECT_BINARY_DIR}/throwkitConfigVersion.cmake
        DESTINATION ${THROWKIT_CMAKE_DIR})

# pkg-config: the prefix is the one given at install time (cmake --install --prefix DIR), so
# the file is written by an install step rather than at configure time.
install(CODE "
  set(CMAKE_INSTALL_LIBDIR \"${CMAKE_INSTALL_LIBDIR}\")
  set(CMAKE_INSTALL_INCLUDEDIR \"${CMAKE_INSTALL_INCLUDEDIR}\")
  set(PROJECT_VERSION \"${PROJECT_VERSION}\")
  set(CMAKE_INSTALL_PREFIX \"\${CMAKE_INSTALL_PREFIX}\")
  configure_file(\"${PROJECT_SOURCE_DIR}/cmake/throwkit.pc.in\" \"${PROJECT_BINARY_DIR}/pkgconfig/throwkit.pc\" @ONLY)
  file(INSTALL \"${PROJECT_BINARY_DIR}/pkgconfig/throwkit.pc\"
       DESTINATION \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/pkgconfig\")
")

# Man pages from each tool's --help (scripts/man-from-help.sh), rebuilt whenever the tool is.
get_property(THROWKIT_TOOLS GLOBAL PROPERTY THROWKIT_TOOLS)
# The tools built, one a line (tests/install_tree.sh checks each one's installed files), and the
# completion script that registers them all.
string(REPLACE ";" "\n" tool_lines "${THROWKIT_TOOLS}")
file(WRITE ${PROJECT_BINARY_DIR}/throwkit-tools.txt "${tool_lines}\n")
string(REPLACE ";" " " THROWKIT_TOOL_NAMES "${THROWKIT_TOOLS}")
configure_file(${PROJECT_SOURCE_DIR}/scripts/throwkit-completion.bash.in
               ${PROJECT_BINARY_DIR}/bash-completion/throwkit @ONLY)
set(THROWKIT_MAN_DIR ${PROJECT_BINARY_DIR}/man)
set(man_pages "")
foreach(tool IN LISTS THROWKIT_TOOLS)
  set(page ${THROWKIT_MAN_DIR}/${tool}.1)
  add_custom_command(OUTPUT ${page}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${THROWKIT_MAN_DIR}
    COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/man-from-help.sh $<TARGET_FILE:${tool}> ${page} ${THROWKIT_TOOLS}
    DEPENDS ${tool} ${PROJECT_SOURCE_DIR}/scripts/man-from-help.sh ${PROJECT_SOURCE_DIR}/scripts/temp_file.sh
    COMMENT "Man page ${tool}.1 from ${tool} --help")
  list(APPEND man_pages ${page})
  install(FILES ${PROJECT_BINARY_DIR}/bash-completion/throwkit
          DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME ${tool})
endforeach()
add_custom_target(man_pages ALL DEPENDS ${man_pages})
install(FILES ${man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

install(FILES README.md LICENSE CITATION.cff DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)
install(FILES scripts/data.mk DESTINATION ${CMAKE_INSTALL_DATADIR}/throwkit/scripts)
# The plot scripts take their inputs (and BIN, where they call a tool) as arguments or variables.
install(PROGRAMS scripts/plot_bottle_fig46.sh scripts/plot_flip_grid.sh scripts/plot_hedgehog.sh
                 scripts/plot_query.sh scripts/plot_sim.sh scripts/plot_trajectory.sh
        DESTINATION ${CMAKE_INSTALL_DATADIR}/throwkit/scripts)
install(FILES scripts/plot_common.sh DESTINATION ${CMAKE_INSTALL_DATADIR}/throwkit/scripts)  # sourced by them
