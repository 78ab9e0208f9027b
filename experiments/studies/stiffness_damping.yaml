# Spring K x damper D over the C++ droptest's argument ranges (K 200-1500,
# D 5-150), a level drop from 0.1 m at 10 ms updates.
extends: base/droptest.yaml
name: stiffness_damping
model:
  initial: {drop_height: 0.1}
sweep:
  grid:
    model.joints.stiffness: {linspace: [200, 1500, 14]}
    model.joints.damping: {linspace: [5, 150, 11]}
