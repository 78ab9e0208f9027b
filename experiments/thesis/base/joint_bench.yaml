# The thesis's bench joint actuator for Figures 6.2-6.5 (Chapter VI.B,
# joint.instance.cl): the move list (+1/4, +1/2, -1, -1/2, +1, +3) rev on
# 60 s axes, viscous friction reflected as the Lisp listing did (Fv_L/n).
# Not an experiment itself: the figure files extend it.
description: thesis bench joint actuator, move list of Figures 6.2-6.5
model:
  type: joint_actuator
  gear:
    ratio: 200
    viscous_reflection: listing
  driver:
    error_gain: 150
    velocity_gain: 5
    current_gain: 0.5
    voltage_limit: 75
  control_period: 0.001
command:
  type: move_list
  moves_rev: [0.25, 0.5, -1.0, -0.5, 1.0, 3.0]
  move_timeout: 30
integrator:
  type: euler
  substeps: 1
stop:
  time: 60
output:
  sample_period: 0.01
