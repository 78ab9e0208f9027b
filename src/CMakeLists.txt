# The aquasim library (everything but main) and the aquasim executable.
add_library(aquasim_core STATIC
  common/bounded_file.cc
  common/errors.cc
  config/document.cc
  config/experiment_loader.cc
  config/json.cc
  config/markdown_writer.cc
  config/model_files.cc
  config/model_traits.cc
  config/number_format.cc
  config/number_text.cc
  config/provenance.cc
  config/schema_writer.cc
  config/search_spec.cc
  config/signal_reference.cc
  config/signal_selection.cc
  config/sweep.cc
  config/yaml_reader.cc
  config/yaml_shape.cc
  config/yaml_writer.cc
  integrators/cvode_integrator.cc
  integrators/small_vector_ops.cc
  integrators/continuous_system.cc
  integrators/explicit_euler.cc
  integrators/semi_implicit_euler.cc
  io/chunk_encoder.cc
  io/content_checksum.cc
  io/hdf5_handle.cc
  io/height_grid_file.cc
  io/output_paths.cc
  io/results_file.cc
  io/results_merge.cc
  io/results_reader.cc
  io/results_writer.cc
  io/search_tables.cc
  models/hexapod/continuous_leg_forces.cc
  models/hexapod/energy_balance.cc
  models/hexapod/gait_check.cc
  models/hexapod/gait_commander.cc
  models/hexapod/gait_metrics.cc
  models/hexapod/gait_plan.cc
  models/hexapod/height_map_ground.cc
  models/hexapod/held_leg_forces.cc
  models/hexapod/held_inertial_leg_forces.cc
  models/hexapod/continuous_inertial_leg_forces.cc
  models/hexapod/leg_dynamics.cc
  models/hexapod/massless_legs.cc
  models/hexapod/inertial_legs.cc
  models/hexapod/implicit_damping.cc
  models/hexapod/hexapod.cc
  models/hexapod/hexapod_metrics.cc
  models/hexapod/hexapod_params.cc
  models/hexapod/servo_joints.cc
  models/hexapod/support_polygon.cc
  models/hexapod/hexapod_parts.cc
  models/hexapod/hexapod_signals.cc
  models/hexapod/hexapod_layout.cc
  models/hexapod/joint_trajectories.cc
  models/hexapod/leg_kinematics.cc
  models/hexapod/pinned_leg.cc
  models/hexapod/rigid_body.cc
  models/hexapod/servo_actuator.cc
  models/hexapod/rotor_inertia.cc
  models/hexapod/servo_drive.cc
  models/joint_actuator/analog_controller.cc
  search/bisection.cc
  search/criterion.cc
  search/minimization.cc
  search/optimizer_start.cc
  search/search_plan.cc
  models/joint_actuator/joint_actuator.cc
  models/joint_actuator/joint_actuator_metrics.cc
  models/joint_actuator/joint_actuator_params.cc
  models/joint_actuator/joint_command_sequencer.cc
  models/joint_actuator/joint_mechanics.cc
  models/joint_actuator/ramped_order_sequencer.cc
  models/joint_actuator/sampled_controller.cc
  runner/interrupt.cc
  runner/output_lock.cc
  runner/progress.cc
  runner/results_header.cc
  runner/run_experiment.cc
  runner/run_journal.cc
  runner/search_runner.cc
  runner/shard.cc
  runner/sweep_runner.cc
  sim/hybrid_model.cc
  sim/simulator.cc
  ${AQUASIM_GENERATED_DIR}/build_info.cc
)
add_dependencies(aquasim_core aquasim_version)
target_include_directories(aquasim_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(aquasim_core SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(aquasim_core PUBLIC
  Eigen3::Eigen yaml-cpp ${HDF5_C_LIBRARIES} SUNDIALS::cvode_shared
  SUNDIALS::nvecserial_shared PkgConfig::NLOPT_CXX PkgConfig::LIBDEFLATE)
target_compile_definitions(aquasim_core PUBLIC ${HDF5_DEFINITIONS})

add_executable(aquasim
  cli/main.cc
  cli/command_help.cc
  cli/run_command.cc
  cli/run_search.cc
  cli/plan_command.cc
  cli/validate_command.cc
  cli/schema_command.cc
  cli/info_command.cc
  cli/merge_command.cc
  cli/load_flags.cc
)
target_link_libraries(aquasim PRIVATE aquasim_core CLI11::CLI11)

# The headers most of the compile time goes to, parsed once per target:
# CLI11 is header-only (about 12 s in each command's file), Eigen's dense
# solvers and yaml-cpp are in most of the library's files.
if(AQUASIM_PRECOMPILED_HEADERS)
  target_precompile_headers(aquasim PRIVATE <CLI/CLI.hpp> <yaml-cpp/yaml.h> <string> <vector>)
endif()
