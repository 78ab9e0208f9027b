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
option(AQUASIM_BUILD_VIEWER "Bundle the 3D replay page's script (viewer/, needs Node.js)" ON)
option(AQUASIM_PRECOMPILED_HEADERS
       "Precompile the heavy library headers (CLI11, Eigen, yaml-cpp: most of the build's time)" ON)
# Unity builds: the sources compiled in batches of 8 as one translation unit
# each, so Eigen, yaml-cpp, CLI11 and HDF5 are parsed once a batch: a Release
# build takes 297 s of CPU instead of 627 (159 s instead of 341 on two
# cores), with bit-identical results (no fast-math: inlining across a batch
# changes no rounding). OFF compiles file by file (for editing one file
# often, or to check that each file includes what it uses).
option(AQUASIM_UNITY_BUILD "Compile the sources in batches (unity build)" ON)
if(AQUASIM_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()

include(cmake/RequireDebianPackage.cmake)
aquasim_require_package(Eigen3 libeigen3-dev CONFIG)
aquasim_require_package(SUNDIALS libsundials-dev CONFIG COMPONENTS cvode nvecserial)
aquasim_require_package(yaml-cpp libyaml-cpp-dev CONFIG)
aquasim_require_package(CLI11 libcli11-dev CONFIG)
aquasim_require_package(HDF5 libhdf5-dev MODULE COMPONENTS C)
# zlib: the unit tests inflate stored chunks to check their layout.
aquasim_require_package(ZLIB zlib1g-dev MODULE)
# NLopt's C++ build, through pkg-config (its CMake config directory,
# nlopt_cxx, is shadowed by the C library's, nlopt).
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(NLOPT_CXX QUIET IMPORTED_TARGET nlopt_cxx)
  pkg_check_modules(LIBDEFLATE QUIET IMPORTED_TARGET libdeflate)
endif()
if(NOT TARGET PkgConfig::LIBDEFLATE)
  message(FATAL_ERROR
    "aquasim needs libdeflate (the signal chunks' compressor), which was not found. Install "
    "the Debian packages 'libdeflate-dev' and 'pkg-config', or run scripts/bootstrap.sh.")
endif()
if(NOT TARGET PkgConfig::NLOPT_CXX)
  message(FATAL_ERROR
    "aquasim needs NLopt's C++ library, which was not found. Install the Debian packages "
    "'libnlopt-cxx-dev' and 'pkg-config', or run scripts/bootstrap.sh, which installs every "
    "missing dependency.")
endif()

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

if(AQUASIM_BUILD_VIEWER)
  include(GNUInstallDirs)
  add_subdirectory(viewer)
endif()

if(AQUASIM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(AQUASIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Installation (`cmake --install build --prefix P`, `make install PREFIX=P`):
# the program and the analysis launcher in P/bin, the analysis scripts, the
# schema and the shipped experiments in P/share/aquasim, the documents in
# P/share/doc/aquasim, the bash completion where bash-completion looks.
include(GNUInstallDirs)
install(TARGETS aquasim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS scripts/aquasim-analysis DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY analysis/ DESTINATION ${CMAKE_INSTALL_DATADIR}/aquasim/analysis
        FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
# The results package for users' own Python (import aquasim): on Python's
# path for the prefix /usr (the Debian package), else PYTHONPATH.
install(DIRECTORY analysis/aquasim DESTINATION lib/python3/dist-packages
        FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
install(FILES schemas/experiment.schema.json DESTINATION ${CMAKE_INSTALL_DATADIR}/aquasim/schemas)
install(DIRECTORY experiments/ DESTINATION ${CMAKE_INSTALL_DATADIR}/aquasim/experiments)
install(FILES README.md LICENSE CITATION.cff DESTINATION ${CMAKE_INSTALL_DOCDIR})
# The licences in Debian's machine-readable format (aquasim's, and the
# bundled viewer libraries'), where Debian keeps a package's copyright.
install(FILES packaging/copyright DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} FILES_MATCHING PATTERN "*.md")
# The man page, aquasim(1), from the program's own help (help2man, from
# Debian through the bootstrap); without help2man the build says so and
# installs none.
find_program(AQUASIM_HELP2MAN help2man)
if(AQUASIM_HELP2MAN)
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/aquasim.1
                     COMMAND ${PROJECT_SOURCE_DIR}/scripts/man-page.sh $<TARGET_FILE:aquasim>
                             ${CMAKE_BINARY_DIR}/aquasim.1
                     DEPENDS aquasim ${PROJECT_SOURCE_DIR}/scripts/man-page.sh
                     COMMENT "aquasim.1 from the program's help (help2man)")
  add_custom_target(aquasim_man_page ALL DEPENDS ${CMAKE_BINARY_DIR}/aquasim.1)
  install(FILES ${CMAKE_BINARY_DIR}/aquasim.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "help2man not found: no man page (Debian: help2man; scripts/bootstrap.sh installs it)")
endif()
# The cluster scripts (a Slurm array and its merge; the Make recipe for any
# machine): P/share/aquasim/slurm, P/share/aquasim/shards.mk.
install(PROGRAMS scripts/slurm/submit.sh scripts/slurm/aquasim-shard.sbatch
                 scripts/slurm/aquasim-merge.sbatch
        DESTINATION ${CMAKE_INSTALL_DATADIR}/aquasim/slurm)
install(FILES scripts/shards.mk DESTINATION ${CMAKE_INSTALL_DATADIR}/aquasim)
install(FILES scripts/aquasim-completion.bash
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME aquasim)

# A Debian package (`make deb`: build/aquasim_VERSION_ARCH.deb): the
# libraries' packages found by dpkg-shlibdeps, the analysis scripts' Python
# packages named.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME aquasim)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "batch experiment runner for the Aquarobot thesis's actuator and hexapod models")
# The package's maintainer, "Name <email>": whoever builds it, as Debian's
# own tools take it (DEBFULLNAME and DEBEMAIL), else git's user.name and
# user.email, else -DAQUASIM_MAINTAINER=...; `make deb` refuses to build a
# package without one.
set(AQUASIM_MAINTAINER "" CACHE STRING "The Debian package's maintainer, \"Name <email>\"")
set(aquasim_maintainer "${AQUASIM_MAINTAINER}")
if(aquasim_maintainer STREQUAL "" AND DEFINED ENV{DEBFULLNAME} AND DEFINED ENV{DEBEMAIL})
  set(aquasim_maintainer "$ENV{DEBFULLNAME} <$ENV{DEBEMAIL}>")
endif()
if(aquasim_maintainer STREQUAL "")
  find_package(Git QUIET)
  if(GIT_FOUND)
    execute_process(COMMAND ${GIT_EXECUTABLE} config user.name WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                    OUTPUT_VARIABLE git_name OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    execute_process(COMMAND ${GIT_EXECUTABLE} config user.email WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                    OUTPUT_VARIABLE git_email OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(NOT git_name STREQUAL "" AND NOT git_email STREQUAL "")
      set(aquasim_maintainer "${git_name} <${git_email}>")
    endif()
  endif()
endif()
set(CPACK_PACKAGE_CONTACT "${aquasim_maintainer}")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${aquasim_maintainer}")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "python3, python3-h5py, python3-numpy, python3-matplotlib, python3-pandas, python3-xarray")
set(CPACK_STRIP_FILES ON)
include(CPack)
