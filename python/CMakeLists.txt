# The Python module `volohm`: a pybind11 extension (`volohm._volohm`) over
# the libraries, and the pure-Python Gymnasium layer beside it
# (python/volohm/*.py), laid out in <build>/python so that
# PYTHONPATH=<build>/python imports it from the build tree. Built when
# Debian's python3-dev and pybind11-dev are found; /usr/bin/python3 is the
# interpreter unless Python3_EXECUTABLE says otherwise (the python3 first on
# PATH may be another one, without numpy).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "volohm: no Python module (needs python3-dev and pybind11-dev)")
  set(VOLOHM_PYTHON_FOUND OFF PARENT_SCOPE)
  return()
endif()
set(VOLOHM_PYTHON_FOUND ON PARENT_SCOPE)
set(VOLOHM_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)
set(VOLOHM_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
set(VOLOHM_PYTHON_DIR ${VOLOHM_PYTHON_DIR} PARENT_SCOPE)

pybind11_add_module(volohm_python MODULE
  bindings/actions.cc
  bindings/experiments_bindings.cc
  bindings/frozen_lake_bindings.cc
  bindings/module.cc
  bindings/nav_bindings.cc
  bindings/rule_bindings.cc)
target_include_directories(volohm_python PRIVATE ${VOLOHM_ROOT})
target_link_libraries(volohm_python PRIVATE volohm_compare volohm_replicate
  volohm_navigation volohm_learning volohm_planning volohm_mapping volohm_core)
set_target_properties(volohm_python PROPERTIES
  OUTPUT_NAME _volohm
  LIBRARY_OUTPUT_DIRECTORY ${VOLOHM_PYTHON_DIR}/volohm)

file(GLOB VOLOHM_PY_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/volohm/*.py)
foreach(source ${VOLOHM_PY_SOURCES})
  get_filename_component(name ${source} NAME)
  configure_file(${source} ${VOLOHM_PYTHON_DIR}/volohm/${name} COPYONLY)
endforeach()

# `cmake --install`: the package into PREFIX/lib/pythonX.Y/site-packages
# (set VOLOHM_PYTHON_INSTALL_DIR for another place); the installed package
# finds the shared data in PREFIX/share/volohm/data.
include(GNUInstallDirs)
set(VOLOHM_PYTHON_INSTALL_DIR
  "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
  CACHE PATH "where cmake --install puts the volohm Python package")
set(VOLOHM_PYTHON_INSTALL_DIR ${VOLOHM_PYTHON_INSTALL_DIR} PARENT_SCOPE)
install(TARGETS volohm_python
        LIBRARY DESTINATION ${VOLOHM_PYTHON_INSTALL_DIR}/volohm)
install(FILES ${VOLOHM_PY_SOURCES}
        DESTINATION ${VOLOHM_PYTHON_INSTALL_DIR}/volohm)
