# Servo-driven hexapod dropped from 0 to 0.5 m, holding its stance
# (issue 8): sag, settling, peak forces, currents and voltages against the
# drop height. Compare spring_damper_vs_servo.yaml for the thesis's
# spring-damper legs under the same drops.
extends: base/servo_droptest.yaml
name: servo_drop_height
sweep:
  grid:
    model.initial.drop_height: {linspace: [0, 0.5, 6]}
