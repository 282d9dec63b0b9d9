cmake_minimum_required(VERSION 3.16)
project(volohm LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
add_compile_options(-Wall -Wextra -Wpedantic)

option(VOLOHM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(VOLOHM_BUILD_BENCH "Build volohm_bench (Google Benchmark)" ON)
option(VOLOHM_BUILD_PYTHON "Build the Python module (pybind11) when Python is found" ON)
option(VOLOHM_BUILD_FUZZERS "Build the libFuzzer targets (clang; scripts/fuzz.sh)" OFF)

# The Python module is a shared object linking the static libraries: they
# are built position-independent when it is built.
if(VOLOHM_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.71 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 QUIET CONFIG)
find_package(Threads REQUIRED)
find_package(Ceres 2 REQUIRED)

include(cmake/version.cmake)

# Every layer includes from the repository root: "core/rng.h".
set(VOLOHM_ROOT "${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(core)
add_subdirectory(mapping)
add_subdirectory(planning)
add_subdirectory(learning)
add_subdirectory(navigation)
add_subdirectory(experiments)
add_subdirectory(apps)
if(VOLOHM_BUILD_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(fuzz)

include(cmake/install.cmake)

if(VOLOHM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VOLOHM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
