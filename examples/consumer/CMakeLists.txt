# A project of its own that uses an installed volohm:
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=PREFIX
cmake_minimum_required(VERSION 3.16)
project(volohm_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(volohm REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE volohm::navigation)
