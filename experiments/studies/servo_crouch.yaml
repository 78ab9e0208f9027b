# Crouch and rise: standing on all six legs, every leg orders joint 2 from
# 25 to 40 deg and joint 3 from -115 to -130 deg over 2 s, holds 1 s and
# rises back over 2 s; the servo joints follow (tracking error, currents).
extends: base/servo_droptest.yaml
name: servo_crouch
model:
  initial: {drop_height: 0}
  joints:
    type: servo
    control_period: 0.0001
    trajectory:
      times: [0.5, 2.5, 3.5, 5.5]
      theta1_deg: [0, 0, 0, 0]
      theta2_deg: [25, 40, 40, 25]
      theta3_deg: [-115, -130, -130, -115]
stop:
  time: 7
