cmake_minimum_required(VERSION 3.25)
project(phongcheck VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

include(cmake/CompileOptions.cmake)
include(cmake/Dependencies.cmake)

add_subdirectory(reference)
add_subdirectory(harness)

# The libFuzzer targets alone (clang; see tests/fuzz/CMakeLists.txt).
option(PHONGCHECK_FUZZ "Build only the libFuzzer targets of tests/fuzz" OFF)
if(PHONGCHECK_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

option(PHONGCHECK_BENCH "Build the benchmarks in bench/" ON)
if(PHONGCHECK_BENCH)
  add_subdirectory(bench)
endif()
