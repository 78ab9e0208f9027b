# Large-sweep benchmark (docs/performance.md, "Large sweeps"): short runs of
# the bench actuator (one 0.05 rev move, stopping at its completion after
# 0.9-2.7 s; every signal every 10 ms, 11 signals × up to 274 samples) at
# uniformly drawn gains; bench/large_sweep.sh sets the count to 10^3, 10^4
# and 10^5 (random draws are computed per run, so the sweep's definition
# does not grow with its size, unlike a grid's value lists).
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
  random:
    count: 1000
    seed: 2026
    method: uniform
    parameters:
      model.driver.error_gain: [100, 250]
      model.driver.velocity_gain: [2, 12]
