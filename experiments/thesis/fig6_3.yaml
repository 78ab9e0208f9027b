# Figure 6.3a-d: velocity feedback gain G_v = 3, 5, 7, 20 with current
# feedback off (G_i = 0), error gain 150. The thesis: higher G_v slows the
# response, lower allows overshoot; 3-7 satisfactory.
extends: base/joint_bench.yaml
name: fig6_3
description: velocity feedback gain study, current feedback off (thesis Figure 6.3a-d)
model:
  driver:
    current_gain: 0
sweep:
  grid:
    model.driver.velocity_gain: [3, 5, 7, 20]
