# A tumbling drop: the robot leaves 1 m above the ground spinning about its
# pitch axis (body y) at 0 ... 4 rad/s. The attitude is a rotation matrix, so
# any orientation is fine in the air; what decides the outcome is the
# landing: slow tumbles land on the feet and settle, fast ones turn the body
# over and its centre reaches the ground (those runs fail with that reason;
# the rest of the sweep completes). Legs' forces continuous, CVODE with
# touchdown and release located as roots.
extends: base/droptest.yaml
name: tumbling_drop
model:
  initial: {drop_height: 1.0}
  leg_forces: continuous
integrator: {type: cvode, rtol: 1.0e-6, atol: 1.0e-7}
stop:
  time: 10
output:
  sample_period: 0.01
sweep:
  grid:
    model.initial.pitch_rate: [0, 0.5, 1.0, 1.5, 2.0, 4.0]
