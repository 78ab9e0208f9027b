# A straight tripod walk on flat ground: legs 1, 3, 5 against 2, 4, 6
# (duty factor 1/2), 10 cm/s, 0.3 m strides (3 s cycles), 20 s. The gait is
# mirror-symmetric about the walking direction: no yaw, no sideways drift.
extends: base/servo_walk.yaml
name: tripod_flat
description: Tripod gait, 10 cm/s, flat ground
model:
  joints:
    gait: {pattern: tripod, forward_speed: 0.1, stride_length: 0.3, step_height: 0.08}
