cmake_minimum_required(VERSION 3.20)
project(haulpath VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(HAULPATH_BUILD_TESTS "Build the tests (sanitized)" ON)
option(HAULPATH_BUILD_BENCH "Build the benchmarks" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/third_party)
include(HaulpathWarnings)
include(HaulpathDependencies)

add_subdirectory(core)
add_subdirectory(app)
add_subdirectory(tools)

if(HAULPATH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HAULPATH_BUILD_BENCH AND TARGET benchmark::benchmark)
  add_subdirectory(bench)
endif()
