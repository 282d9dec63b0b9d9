# `cmake --install`: the binary, the libraries of every layer, their public
# headers (include/volohm/<layer>/...; internal/ folders stay private) and
# volohmConfig.cmake, so that another project can
#   find_package(volohm REQUIRED)
#   target_link_libraries(app PRIVATE volohm::navigation)
# (examples/consumer does, in CI). The shared data, when it lies beside the
# source tree, goes to share/volohm/data, where core::DefaultDataDir finds it.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(VOLOHM_LAYERS core mapping planning learning navigation replicate compare
                  tune)
set(VOLOHM_LAYER_TARGETS)
foreach(layer IN LISTS VOLOHM_LAYERS)
  list(APPEND VOLOHM_LAYER_TARGETS volohm_${layer})
  set_target_properties(volohm_${layer} PROPERTIES EXPORT_NAME ${layer})
endforeach()

install(TARGETS volohm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ${VOLOHM_LAYER_TARGETS} EXPORT volohmTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(dir core mapping planning learning navigation experiments)
  install(DIRECTORY ${VOLOHM_ROOT}/${dir}
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/volohm
          FILES_MATCHING PATTERN "*.h"
          PATTERN "internal" EXCLUDE)
endforeach()

set(VOLOHM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/volohm)
install(EXPORT volohmTargets NAMESPACE volohm::
        DESTINATION ${VOLOHM_CMAKE_DIR})
configure_package_config_file(${VOLOHM_ROOT}/cmake/volohmConfig.cmake.in
  ${CMAKE_BINARY_DIR}/volohmConfig.cmake
  INSTALL_DESTINATION ${VOLOHM_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/volohmConfigVersion.cmake
  VERSION 0.1 COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/volohmConfig.cmake
              ${CMAKE_BINARY_DIR}/volohmConfigVersion.cmake
        DESTINATION ${VOLOHM_CMAKE_DIR})

get_filename_component(VOLOHM_INSTALL_DATA "${VOLOHM_ROOT}/../shared/data"
                       ABSOLUTE)
if(IS_DIRECTORY ${VOLOHM_INSTALL_DATA})
  install(DIRECTORY ${VOLOHM_INSTALL_DATA}/
          DESTINATION ${CMAKE_INSTALL_DATADIR}/volohm/data)
endif()
