# Sweep-throughput benchmark: a 1 000-run gain grid of the Figure 6.5b move
# list (G_e 100-250 × G_v 2-11.75, G_i 0.5), every signal every 10 ms.
extends: ../experiments/thesis/base/joint_bench.yaml
name: gain_grid
model:
  driver:
    current_gain: 0.5
sweep:
  grid:
    model.driver.error_gain: {linspace: [100, 250, 25]}
    model.driver.velocity_gain: {linspace: [2, 11.75, 40]}
