# The Lisp prototype of Appendix C (aqua-data.cl): K 200 N*m/rad, D 80
# N*m*s/rad, 10 ms updates, rolled 9 degrees, body at z = -1.35 m, i.e. the
# feet 1.35 - 0.8002 = 0.5498 m above the ground at the default angles.
name: droptest_lisp
description: Lisp prototype drop, tilted 9 degrees in roll (thesis Appendix C)
model:
  type: hexapod
  joints: {type: spring_damper, stiffness: 200, damping: 80}
  initial: {drop_height: 0.5498, roll_deg: 9}
  update_period: 0.01
stop:
  time: 20
output:
  sample_period: 0.01
