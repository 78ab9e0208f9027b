# Figure 6.1 of the thesis: +75 V applied to the motor, open loop, through
# the 200:1 gear with no load on the output shaft (Chapter VI.B). The motor
# accelerates to its no-load speed K_t(V_a - K_b w)/R = Fc + Fv w.
name: fig6_1_no_load
description: >-
  No-load joint actuator response with +75 VDC applied to the motor
  (thesis Figure 6.1).
model:
  type: joint_actuator
  gear:
    ratio: 200
  load:
    inertia: 0.0
    coulomb_friction: 0.0
    viscous_friction: 0.0
  control_period: 0.001
command:
  type: open_loop
  source_voltage: 75
stop:
  time: 5
output:
  sample_period: 0.001
