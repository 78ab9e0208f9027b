# Figure 6.5b of the thesis: the joint actuator's response to the move list
# (+1/4, +1/2, -1, -1/2, +1, +3) rev with the optimum gains G_e 150, G_v 5,
# G_i 0.5 (Chapter VI.B). The bench instance of joint.instance.cl; viscous
# friction reflected as the Lisp listing did (Fv_L/n), as Chapter VI ran.
name: fig6_5b
description: >-
  Joint actuator response, velocity feedback gain 5, error gain 150,
  current feedback gain 0.5 (thesis Figure 6.5b).
model:
  type: joint_actuator
  motor:
    inertia: 0.0005
    coulomb_friction: 0.0075
    viscous_friction: 0.00004
    torque_constant: 0.005
    back_emf_constant: 0.255
    armature_resistance: 1.0
    brush_drop_max: 2.0
    brush_drop_half_voltage: 3.0
  gear:
    ratio: 200
    viscous_reflection: listing
  load:
    inertia: 5.0
    coulomb_friction: 0.1
    viscous_friction: 0.02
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
