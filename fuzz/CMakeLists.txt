# libFuzzer target (clang only): `make fuzz` configures a clang build with
# AQUASIM_BUILD_FUZZERS=ON, where everything is compiled with
# -fsanitize=fuzzer-no-link,address,undefined and this target links libFuzzer.
add_executable(aquasim_fuzz_experiment experiment_fuzzer.cc)
target_compile_options(aquasim_fuzz_experiment PRIVATE -fsanitize=fuzzer)
target_link_options(aquasim_fuzz_experiment PRIVATE -fsanitize=fuzzer)
target_link_libraries(aquasim_fuzz_experiment PRIVATE aquasim_core)
