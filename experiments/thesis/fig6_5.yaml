# Figure 6.5a-d: velocity feedback gain G_v = 3, 5, 7, 10 with current
# feedback G_i = 0.5, error gain 150. The thesis: G_v = 5 optimum.
extends: base/joint_bench.yaml
name: fig6_5
description: velocity feedback gain study with current feedback 0.5 (thesis Figure 6.5a-d)
model:
  driver:
    current_gain: 0.5
sweep:
  grid:
    model.driver.velocity_gain: [3, 5, 7, 10]
