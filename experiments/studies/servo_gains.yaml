# The thesis's driver gains inside the robot (it never saw them there):
# velocity feedback G_v 3-10 against current feedback G_i 0-0.7 (G_e 150),
# the same on all 18 joints (the six keys are zipped: 16 runs, every pair
# once), a 0.2 m drop holding the stance. plot_drop_study.py draws heat maps
# over the first two keys (the shoulder's G_v and G_i, equal to the knees').
extends: base/servo_droptest.yaml
name: servo_gains
model:
  initial: {drop_height: 0.2}
sweep:
  zip:
    model.joints.shoulder.velocity_gain: [3, 3, 3, 3, 5, 5, 5, 5, 7, 7, 7, 7, 10, 10, 10, 10]
    model.joints.shoulder.current_gain: [0, 0.3, 0.5, 0.7, 0, 0.3, 0.5, 0.7, 0, 0.3, 0.5, 0.7, 0, 0.3, 0.5, 0.7]
    model.joints.knee1.velocity_gain: [3, 3, 3, 3, 5, 5, 5, 5, 7, 7, 7, 7, 10, 10, 10, 10]
    model.joints.knee1.current_gain: [0, 0.3, 0.5, 0.7, 0, 0.3, 0.5, 0.7, 0, 0.3, 0.5, 0.7, 0, 0.3, 0.5, 0.7]
    model.joints.knee2.velocity_gain: [3, 3, 3, 3, 5, 5, 5, 5, 7, 7, 7, 7, 10, 10, 10, 10]
    model.joints.knee2.current_gain: [0, 0.3, 0.5, 0.7, 0, 0.3, 0.5, 0.7, 0, 0.3, 0.5, 0.7, 0, 0.3, 0.5, 0.7]
