# libFuzzer target (clang only), built inside the AddressSanitizer +
# UBSan build (`make sanitizers` / `make fuzz`, AQUASIM_BUILD_FUZZERS=ON).
# Only the code under test — the experiment loader and sweep expansion in
# src/config — is compiled again here with coverage instrumentation
# (-fsanitize=fuzzer); these objects take the place of the library's copies
# at link time, and the rest comes from aquasim_core as the tests use it
# (instrumenting all of it made the sanitizer test suite ten times slower).
set(AQUASIM_FUZZED_SOURCES
  ${PROJECT_SOURCE_DIR}/src/config/document.cc
  ${PROJECT_SOURCE_DIR}/src/config/experiment_loader.cc
  ${PROJECT_SOURCE_DIR}/src/config/number_format.cc
  ${PROJECT_SOURCE_DIR}/src/config/number_text.cc
  ${PROJECT_SOURCE_DIR}/src/config/provenance.cc
  ${PROJECT_SOURCE_DIR}/src/config/sweep.cc
  ${PROJECT_SOURCE_DIR}/src/config/yaml_reader.cc
  ${PROJECT_SOURCE_DIR}/src/config/yaml_shape.cc
  ${PROJECT_SOURCE_DIR}/src/config/yaml_writer.cc
)
add_executable(aquasim_fuzz_experiment experiment_fuzzer.cc ${AQUASIM_FUZZED_SOURCES})
target_compile_options(aquasim_fuzz_experiment PRIVATE -fsanitize=fuzzer)
target_link_options(aquasim_fuzz_experiment PRIVATE -fsanitize=fuzzer)
target_link_libraries(aquasim_fuzz_experiment PRIVATE aquasim_core)
# The fuzzed sources' own objects must stand alone for that: out of the
# unity batches, both here and in aquasim_core (a batch pulled into the link
# for another file's symbols would bring a second copy of theirs).
set_target_properties(aquasim_fuzz_experiment PROPERTIES UNITY_BUILD OFF)
set_source_files_properties(${AQUASIM_FUZZED_SOURCES} DIRECTORY ${PROJECT_SOURCE_DIR}/src
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
