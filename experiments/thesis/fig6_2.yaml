# Figure 6.2: error gain 150 with velocity and current feedback disabled.
extends: base/joint_bench.yaml
name: fig6_2
description: error signal gain 150, velocity and current feedback disabled (thesis Figure 6.2)
model:
  driver:
    error_gain: 150
    velocity_gain: 0
    current_gain: 0
