# The omega x r ablation of Chapter VII.A: without the rotational term in the
# foot velocity, a tilted drop "never stops rocking".
extends: base/droptest.yaml
name: omega_cross_r
model:
  initial: {drop_height: 0.05, roll_deg: 9}
stop:
  time: 30
sweep:
  grid:
    model.joints.omega_cross_r: [true, false]
