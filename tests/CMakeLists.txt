# Unit tests (GoogleTest) and end-to-end CLI tests (Python), all run by CTest.
find_package(GTest CONFIG QUIET)
if(NOT GTest_FOUND)
  message(FATAL_ERROR "aquasim tests need GoogleTest: apt-get install libgtest-dev "
                      "(or run scripts/bootstrap.sh)")
endif()
include(GoogleTest)

add_executable(aquasim_unit_tests
  unit/analog_joint_actuator_test.cc
  unit/brush_drop_test.cc
  unit/chunk_encoder_test.cc
  unit/document_test.cc
  unit/friction_test.cc
  unit/hexapod_test.cc
  unit/integrator_conformance_test.cc
  unit/joint_actuator_test.cc
  unit/joint_command_test.cc
  unit/limits_test.cc
  unit/metrics_test.cc
  unit/gait_test.cc
  unit/ground_test.cc
  unit/model_parts_test.cc
  unit/model_layout_test.cc
  unit/integrator_choice_test.cc
  unit/rotor_inertia_test.cc
  unit/shard_test.cc
  unit/simulator_test.cc
  unit/small_vector_ops_test.cc
  unit/sweep_runner_test.cc
  unit/search_test.cc
  unit/signal_selection_test.cc
  unit/servo_actuator_test.cc
  unit/sweep_test.cc
  unit/yaml_reader_test.cc
  unit/yaml_writer_test.cc
  unit/yaml_shape_test.cc
  unit/output_paths_test.cc
  unit/content_checksum_test.cc
  unit/euler_cvode_test.cc
  unit/experiment_loader_test.cc
)
target_link_libraries(aquasim_unit_tests PRIVATE aquasim_core GTest::gtest_main ZLIB::ZLIB)
target_compile_definitions(aquasim_unit_tests PRIVATE
  AQUASIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
if(AQUASIM_PRECOMPILED_HEADERS)
  target_precompile_headers(aquasim_unit_tests PRIVATE
    <gtest/gtest.h> <Eigen/Core> <Eigen/Dense> <yaml-cpp/yaml.h> <string> <vector>)
endif()
gtest_discover_tests(aquasim_unit_tests DISCOVERY_TIMEOUT 60)

# The parallel runner's tests alone, for the ThreadSanitizer build (make tsan);
# not built by default (they are also in aquasim_unit_tests).
add_executable(aquasim_runner_tests EXCLUDE_FROM_ALL unit/sweep_runner_test.cc unit/shard_test.cc)
target_link_libraries(aquasim_runner_tests PRIVATE aquasim_core GTest::gtest_main)

# End-to-end tests drive the built program and read its HDF5 output with h5py.
execute_process(
  COMMAND ${CMAKE_SOURCE_DIR}/scripts/find-python.sh
  OUTPUT_VARIABLE AQUASIM_PYTHON OUTPUT_STRIP_TRAILING_WHITESPACE
  ERROR_VARIABLE find_python_error RESULT_VARIABLE find_python_rc)
if(NOT find_python_rc EQUAL 0)
  message(FATAL_ERROR "${find_python_error}")
endif()
message(STATUS "Python for analysis and CLI tests: ${AQUASIM_PYTHON}")

foreach(suite cli sweep bad_inputs schema docs analysis reproduction walking slurm scale_out hardening
              install results_package search output_levers analysis_guards walking_trust
              warnings habits)
  add_test(NAME cli.${suite}
           COMMAND ${AQUASIM_PYTHON} -m unittest -v test_${suite}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/cli)
  set_tests_properties(cli.${suite} PROPERTIES
    ENVIRONMENT "AQUASIM=$<TARGET_FILE:aquasim>;AQUASIM_SOURCE_DIR=${CMAKE_SOURCE_DIR};AQUASIM_PYTHON=${AQUASIM_PYTHON};AQUASIM_BUILD_DIR=${CMAKE_BINARY_DIR};AQUASIM_VIEWER_BUILT=$<BOOL:${AQUASIM_BUILD_VIEWER}>"
    TIMEOUT 600)
endforeach()

# Suites that test the analysis scripts, the documents and the package
# (figures, exports, the generated doc tables of reproduction.md and the
# others, install): their aquasim runs are the same
# as the other suites', so the sanitizer build (make sanitizers) leaves them
# to the Release build (ctest -LE scripts).
set_tests_properties(cli.analysis cli.analysis_guards cli.warnings cli.docs cli.install cli.reproduction
                     cli.habits
                     PROPERTIES LABELS scripts)

# The replay page in headless Chromium (needs the bundled viewer).
if(AQUASIM_BUILD_VIEWER)
  add_test(NAME cli.viewer COMMAND ${AQUASIM_PYTHON} -m unittest -v test_viewer
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/cli)
  set_tests_properties(cli.viewer PROPERTIES
    ENVIRONMENT "AQUASIM=$<TARGET_FILE:aquasim>;AQUASIM_SOURCE_DIR=${CMAKE_SOURCE_DIR};AQUASIM_PYTHON=${AQUASIM_PYTHON};AQUASIM_BUILD_DIR=${CMAKE_BINARY_DIR};AQUASIM_VIEWER_JS=${CMAKE_BINARY_DIR}/viewer/aquasim-viewer.js"
    TIMEOUT 900)
endif()

# The longest suites first (ctest -j runs tests in decreasing COST): on a
# fresh clone ctest has no timings of its own yet, and a long suite started
# last leaves the other core idle while it finishes.
set_tests_properties(cli.scale_out cli.search cli.reproduction cli.walking_trust cli.analysis
                     cli.analysis_guards cli.slurm cli.hardening PROPERTIES COST 100)
if(AQUASIM_BUILD_VIEWER)
  set_tests_properties(cli.viewer PROPERTIES COST 100)
endif()
