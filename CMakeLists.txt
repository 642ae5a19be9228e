cmake_minimum_required(VERSION 3.25)
project(brougham VERSION 0.2.0 DESCRIPTION "A CPU software rasterizer" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BROUGHAM_BUILD_TESTS "Build the tests" ON)
option(BROUGHAM_BUILD_BENCH "Build the benchmarks" ON)
option(BROUGHAM_BUILD_EXERCISES "Build the course's exercises and their checks (exercises/README.md)"
       OFF)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(BroughamDependencies)

# Warnings as an interface target, linked privately by everything the project builds.
add_library(brougham_warnings INTERFACE)
target_compile_options(brougham_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                   -Wnon-virtual-dtor -Wconversion -Wno-sign-conversion)

add_subdirectory(src)
if(BROUGHAM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BROUGHAM_BUILD_EXERCISES)
  enable_testing()
  add_subdirectory(exercises)
endif()
if(BROUGHAM_BUILD_BENCH AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt")
  add_subdirectory(bench)
endif()

include(BroughamInstall)
