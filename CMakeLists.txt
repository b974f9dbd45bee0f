cmake_minimum_required(VERSION 3.22)
project(workcell VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WORKCELL_BUILD_TESTS "Build the GoogleTest suite" OFF)
option(WORKCELL_BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)

# One warning level, set per target (workcell_warnings) so that consumers of the installed
# package never inherit it.
function(workcell_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()

find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# The command line of `workcell` (apps/): header-only, Debian's libcli11-dev.
find_package(CLI11 2.1 CONFIG REQUIRED)

add_subdirectory(common)
add_subdirectory(robot)
add_subdirectory(hpa)
add_subdirectory(placement)
add_subdirectory(io)
add_subdirectory(apps)

include(cmake/WorkcellInstall.cmake)

if(WORKCELL_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(cmake/WorkcellTest.cmake)
  add_subdirectory(tests)
endif()

if(WORKCELL_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: benchmarks are not built")
  endif()
endif()
