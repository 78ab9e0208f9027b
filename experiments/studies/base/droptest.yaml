# Base of the drop-test studies: the C++ droptest's springs and dampers
# (K 500, D 50), a level drop, at the Lisp prototype's 10 ms update (the C++
# listing's 50 ms is unstable under the semi-implicit update: see
# update_period.yaml).
model:
  type: hexapod
  joints: {type: spring_damper, stiffness: 500, damping: 50}
  initial: {drop_height: 0.0}
  update_period: 0.01
stop:
  time: 10
output:
  sample_period: 0.1
