# Walking up a slope: flat for the first 1.2 m, then rising along +x at
# 0-35 deg; the tripod at 5 cm/s with 0.2 m strides plans its footholds on
# the surface and its body (level) over the feet's mean ground, 30 s. From
# 15 deg the uphill feet land late and the tripod is for moments without
# support (a negative stability margin); at 35 deg a foothold is out of
# reach and the run fails with the reason.
extends: base/servo_walk.yaml
name: slope
description: Tripod gait up a slope of 0-20 deg
model:
  ground: {type: slope, angle_deg: 0, direction_deg: 0, start: 1.2}
stop:
  time: 30
sweep:
  grid:
    model.ground.angle_deg: [0, 5, 10, 15, 20, 25, 30, 35]
