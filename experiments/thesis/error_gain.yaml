# The error-gain study of Chapter VI.B: G_e from 100 to 250 with the Figure
# 6.5b feedbacks (G_v 5, G_i 0.5). The thesis: 100-200 satisfactory, 150
# optimum, higher values progressively reduce the effect of the
# degenerative feedback.
extends: base/joint_bench.yaml
name: error_gain
description: error signal gain study, G_v 5 and G_i 0.5 (thesis Chapter VI.B)
model:
  driver:
    velocity_gain: 5
    current_gain: 0.5
sweep:
  grid:
    model.driver.error_gain: {linspace: [100, 250, 7]}
