# Generates version.cc from `git describe` on every build; the file only changes
# (and only triggers a relink) when the description changes.
set(VOLOHM_VERSION_CC "${CMAKE_BINARY_DIR}/generated/version.cc")
add_custom_target(volohm_version_stamp
  COMMAND ${CMAKE_COMMAND}
          -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DOUTPUT=${VOLOHM_VERSION_CC}
          -P ${CMAKE_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${VOLOHM_VERSION_CC}
  COMMENT "volohm version from git describe")
