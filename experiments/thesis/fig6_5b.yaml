# Figure 6.5b of the thesis: the joint actuator's response to the move list
# (+1/4, +1/2, -1, -1/2, +1, +3) rev with the optimum gains G_e 150, G_v 5,
# G_i 0.5 (Chapter VI.B). The bench instance of joint.instance.cl with the
# viscous friction reflected as the Lisp listing did (Fv_L/n): see
# base/joint_bench.yaml. The default experiment of `make demo`.
extends: base/joint_bench.yaml
name: fig6_5b
description: >-
  Joint actuator response, velocity feedback gain 5, error gain 150,
  current feedback gain 0.5 (thesis Figure 6.5b).
model:
  driver:
    error_gain: 150
    velocity_gain: 5
    current_gain: 0.5
