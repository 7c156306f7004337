cmake_minimum_required(VERSION 3.25)
project(hydro-verify VERSION 0.6.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(HYDRO_WERROR "Treat compiler warnings as errors" OFF)
option(HYDRO_BENCHMARKS "Build the Google Benchmarks in solver/bench" ON)

include(cmake/Dependencies.cmake)
include(cmake/HydroTargets.cmake)

enable_testing()
include(GoogleTest)

add_subdirectory(solver)
add_subdirectory(reference)
add_subdirectory(verification)
