# The drops of servo_drop_height.yaml (0-0.5 m, 0.1 ms update, 3 s) with the
# thesis's spring-damper joints (C++ droptest K 500, D 50) instead of the
# servos, for the side-by-side comparison
# (analysis/plot_joint_models.py, figures/studies/joint_models.png).
extends: base/servo_droptest.yaml
name: spring_damper_drops
model:
  joints: {type: spring_damper, stiffness: 500, damping: 50}
sweep:
  grid:
    model.initial.drop_height: {linspace: [0, 0.5, 6]}
