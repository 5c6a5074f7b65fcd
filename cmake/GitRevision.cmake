# Writes the git revision into a generated source at every build, so that binaries and their
# JSON output name the commit they were built from (docs/cli.md, result record: `version`).
set(QUADTUNE_GIT_REVISION_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/generated/git_revision.cpp)
add_custom_target(quadtune_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
          -DOUTPUT=${QUADTUNE_GIT_REVISION_SOURCE}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/WriteGitRevision.cmake
  BYPRODUCTS ${QUADTUNE_GIT_REVISION_SOURCE}
  COMMENT "Recording the git revision")
