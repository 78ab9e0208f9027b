# The rotors' reflected inertia swept from a tenth to twice the NPS
# Aquarobot model's (docs/model.md, "Rotor inertia"; the inertialess servo is
# scale 0: servo_drop_height.yaml's 0.3 m run) in a 0.3 m servo drop: how
# the touchdown's absorbed energy, the peak ground force and current, the sag
# and the settling follow the inertia no spec sheet gives.
extends: base/servo_droptest.yaml
name: servo_rotor_inertia
model:
  joints: {rotor_inertia: {}}
  initial: {drop_height: 0.3}
sweep:
  grid:
    model.joints.rotor_inertia.scale: [0.1, 0.25, 0.5, 1, 1.5, 2]
