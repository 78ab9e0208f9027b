# Figure 6.4a-c: current feedback gain G_i = 0.3, 0.5, 0.7 with velocity
# feedback off (G_v = 0), error gain 150. The thesis: 0.3 negligible change,
# 0.7 some oscillation.
extends: base/joint_bench.yaml
name: fig6_4
description: current feedback gain study, velocity feedback off (thesis Figure 6.4a-c)
model:
  driver:
    velocity_gain: 0
sweep:
  grid:
    model.driver.current_gain: [0.3, 0.5, 0.7]
