# Scale-out tests: a 24-run gain grid of the bench actuator (two moves,
# 16 s), small enough to run many times; its move metrics and events make
# every table of the results file non-trivial.
extends: ../../../experiments/thesis/base/joint_bench.yaml
name: gain_sweep
command:
  moves_rev: [0.25, -0.25]
  move_timeout: 12
stop:
  time: 16
output:
  sample_period: 0.05
sweep:
  grid:
    model.driver.error_gain: [100, 150, 200, 250, 300, 350]
    model.driver.velocity_gain: [3, 5, 7, 20]
