# Memory benchmark: the same runs, one signal every 0.1 s, so that 10 000 runs
# stay a small file; `--set sweep.grid...` sizes it (100 or 10 000 runs).
extends: ../experiments/thesis/base/joint_bench.yaml
name: memory_grid
output:
  sample_period: 0.1
  signals: [joint_position]
sweep:
  grid:
    model.driver.error_gain: {linspace: [100, 250, 10]}
    model.driver.velocity_gain: {linspace: [2, 12, 10]}
