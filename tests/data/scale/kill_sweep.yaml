# Crash-safety tests: 800 runs of the full Figure 6.5b move list (about a
# second of work on two cores) with sparse recording (0.5 s), so that a
# kill can land anywhere in the sweep without large files.
extends: ../../../experiments/thesis/base/joint_bench.yaml
name: kill_sweep
output:
  sample_period: 0.5
sweep:
  grid:
    model.driver.error_gain: {linspace: [100, 250, 20]}
    model.driver.velocity_gain: {linspace: [2, 11.75, 40]}
