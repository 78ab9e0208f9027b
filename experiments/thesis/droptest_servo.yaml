# The thesis's unfinished next step (Chapter VII.B, Appendix B; docs/model.md,
# "Servos"): the C++ droptest (level, from the touching height, 20 s) with
# the thesis's joint actuators in all 18 joints instead of springs and
# dampers, holding the stance with the default gains (150, 5, 0.5).
# Inertialess actuators; legs' forces and the drivers updated every 0.1 ms
# (at 1 ms the held forces diverge and the sampled drivers make the feet
# chatter: experiments/studies/servo_control_period.yaml).
name: droptest_servo
description: Servo-driven hexapod, C++ droptest pose, default driver gains (Chapter VII.B)
model:
  type: hexapod
  joints: {type: servo, control_period: 0.0001}
  initial: {drop_height: 0}
  update_period: 0.0001
stop:
  time: 20
output:
  sample_period: 0.05
