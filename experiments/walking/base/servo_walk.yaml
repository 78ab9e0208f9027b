# The servo-driven Aquarobot walking on flat ground (docs/model.md, "Hexapod,
# the gait"): the thesis's joint actuators in all 18 joints with the
# default gains (150, 5, 0.5), drivers and leg forces updated every 1 ms
# with the joints' rate-dependent torques implicit over the update
# (leg_forces: held_implicit: the listing's explicit hold diverges at 1 ms),
# standing at the touching height for 0.5 s, then a 1 s ramp into a tripod
# gait at 5 cm/s with 0.2 m strides (a 4 s cycle) and 8 cm steps.
name: servo_walk
description: Servo hexapod, tripod gait at 5 cm/s on flat ground
model:
  type: hexapod
  joints:
    type: servo
    control_period: 0.001
    gait:
      pattern: tripod
      forward_speed: 0.05
      stride_length: 0.2
      step_height: 0.08
  initial: {drop_height: 0}
  update_period: 0.001
  leg_forces: held_implicit
stop:
  time: 20
output:
  sample_period: 0.01
