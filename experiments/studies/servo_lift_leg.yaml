# Lift one leg: standing on six legs, leg 1 raises its foot (joint 2 from
# 25 to 40 deg over 1 s), holds it up 1 s and puts it back down over 1 s;
# the body settles on five legs and back on six (release and touchdown
# events, the other legs' currents).
extends: base/servo_droptest.yaml
name: servo_lift_leg
model:
  initial: {drop_height: 0}
  joints:
    type: servo
    control_period: 0.0001
    trajectory:
      times: [0.5, 1.5, 2.5, 3.5]
      theta1_deg: [0, 0, 0, 0]
      theta2_deg: [25, 40, 40, 25]
      theta3_deg: [-115, -115, -115, -115]
      legs: [1]
stop:
  time: 5
