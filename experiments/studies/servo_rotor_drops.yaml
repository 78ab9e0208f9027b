# The servo-driven hexapod dropped from 0 to 0.5 m with its rotors'
# reflected inertia (Chapter VII.B's "added mass"; docs/model.md, "Rotor
# inertia"): the NPS Aquarobot model's inertias, 5.3, 148.5 and 66 kg*m^2 at
# the joints. The same drops, numerics and stance as servo_drop_height.yaml
# (the inertialess servos), for the side-by-side figure
# figures/studies/rotor_inertia.png (docs/reproduction.md).
extends: base/servo_droptest.yaml
name: servo_rotor_drops
model:
  joints: {rotor_inertia: {}}
sweep:
  grid:
    model.initial.drop_height: {linspace: [0, 0.5, 6]}
