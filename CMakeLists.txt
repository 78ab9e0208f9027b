# aquasim: batch experiment runner for the Aquarobot thesis models.
cmake_minimum_required(VERSION 3.22)
project(aquasim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(AQUASIM_WERROR "Treat compiler warnings as errors" OFF)
option(AQUASIM_BUILD_TESTS "Build the test suite" ON)
option(AQUASIM_BUILD_BENCHMARKS "Build the benchmarks (bench/)" ON)
option(AQUASIM_BUILD_FUZZERS "Build the libFuzzer targets (fuzz/, clang only)" OFF)

include(cmake/RequireDebianPackage.cmake)
aquasim_require_package(Eigen3 libeigen3-dev CONFIG)
aquasim_require_package(SUNDIALS libsundials-dev CONFIG COMPONENTS cvode nvecserial)
aquasim_require_package(yaml-cpp libyaml-cpp-dev CONFIG)
aquasim_require_package(CLI11 libcli11-dev CONFIG)
aquasim_require_package(HDF5 libhdf5-dev MODULE COMPONENTS C)
aquasim_require_package(ZLIB zlib1g-dev MODULE)

add_compile_options(-Wall -Wextra -Wpedantic)
if(AQUASIM_WERROR)
  add_compile_options(-Werror)
endif()

# Program version and git revision, regenerated at every build so that the
# provenance stored in results files is never stale.
set(AQUASIM_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
add_custom_target(aquasim_version
  COMMAND ${CMAKE_COMMAND}
          -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DOUTPUT=${AQUASIM_GENERATED_DIR}/build_info.cc
          -DVERSION=${PROJECT_VERSION}
          -P ${CMAKE_SOURCE_DIR}/cmake/WriteBuildInfo.cmake
  BYPRODUCTS ${AQUASIM_GENERATED_DIR}/build_info.cc
  COMMENT "Recording aquasim version and git revision")

add_subdirectory(src)

if(AQUASIM_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "AQUASIM_BUILD_FUZZERS needs clang (apt-get install clang libclang-rt-14-dev)")
  endif()
  add_subdirectory(fuzz)
endif()

if(AQUASIM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(AQUASIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
