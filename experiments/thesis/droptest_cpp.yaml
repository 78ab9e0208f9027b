# The C++ droptest of Appendix D with its defaults: K 500 N*m/rad, D 50
# N*m*s/rad, no drop height (the feet just touch the ground), 50 ms updates,
# level. The thesis (Chapter VI.C) reports that it lands and stands.
name: droptest_cpp
description: C++ droptest defaults (thesis Appendix D, Chapter VI.C)
model:
  type: hexapod
  joints: {type: spring_damper, stiffness: 500, damping: 50}
  initial: {drop_height: 0}
  update_period: 0.05
stop:
  time: 20
output:
  sample_period: 0.05
