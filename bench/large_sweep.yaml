# Large-sweep benchmark (docs/performance.md, "Large sweeps"): short runs of
# the bench actuator (one 0.05 rev move, stopping at its completion after
# 0.9-2.7 s; every signal every 10 ms, 11 signals × up to 274 samples) on a
# gain grid that bench/large_sweep.sh sizes to 10^3, 10^4 and 10^5 runs.
extends: ../experiments/thesis/base/joint_bench.yaml
name: large_sweep
command:
  moves_rev: [0.05]
  move_timeout: 10
stop:
  time: 3
  at_completion: true
output:
  sample_period: 0.01
sweep:
  grid:
    model.driver.error_gain: {linspace: [100, 250, 10]}
    model.driver.velocity_gain: {linspace: [2, 12, 100]}
