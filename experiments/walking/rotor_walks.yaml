# The two flat-ground walks (tripod_flat.yaml, wave_5cms.yaml) with the
# rotors' reflected inertia (docs/model.md, "Rotor inertia"; the NPS
# Aquarobot model's 5.3, 148.5 and 66 kg*m^2 at the joints): a transfer
# leg's joints now take time to follow their orders and each touchdown is a
# plastic impact. docs/walking.md compares them with the inertialess walks.
extends: base/servo_walk.yaml
name: rotor_walks
description: Tripod and wave walks with rotor inertia, flat ground
model:
  joints:
    rotor_inertia: {}
sweep:
  cases:
    - model.joints.gait: {pattern: tripod, forward_speed: 0.1, stride_length: 0.3, step_height: 0.08}
      stop.time: 20
    - model.joints.gait: {pattern: wave, transfer_speed: 0.25, forward_speed: 0.05,
                          stride_length: 0.3, step_height: 0.08}
      stop.time: 30
