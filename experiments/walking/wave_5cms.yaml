# Yoneda and Suzuki's gait algorithm for Aquarobot: a wave gait whose duty
# factor follows from the body speed and the feet's transfer speed,
# beta = v_t / (v_t + v_b) = 0.25 / (0.25 + 0.05) = 5/6 at the default
# 5 cm/s body speed and the 25 cm/s transfer-speed limit: one leg in the
# air at a time, around the body. 0.3 m strides (6 s cycles, 1 s transfers), 30 s.
extends: base/servo_walk.yaml
name: wave_5cms
description: Wave gait (beta from the transfer speed), 5 cm/s, flat ground
model:
  joints:
    gait:
      pattern: wave
      transfer_speed: 0.25
      forward_speed: 0.05
      stride_length: 0.3
      step_height: 0.08
stop:
  time: 30
