# Turning while walking sideways: the tripod at 5 cm/s forward and 2 cm/s
# to the side (body frame) while turning at 0.05 rad/s (a 1.1 m radius
# circle for the body's 5.4 cm/s), 0.2 m strides, 30 s: the footholds
# follow the turning body, the heading drift and the lateral drift against
# the planned circle measure how well the servos follow it.
extends: base/servo_walk.yaml
name: turn
description: Tripod gait turning at 0.05 rad/s while walking sideways
model:
  joints:
    gait:
      pattern: tripod
      forward_speed: 0.05
      sideways_speed: 0.02
      yaw_rate: 0.05
      stride_length: 0.2
      step_height: 0.08
stop:
  time: 30
