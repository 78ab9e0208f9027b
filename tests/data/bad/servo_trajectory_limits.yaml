name: servo_trajectory_limits
model:
  type: hexapod
  update_period: 0.0001
  joints:
    type: servo
    control_period: 0.0001
    trajectory:
      times: [1, 2]
      theta1_deg: [0, 0]
      theta2_deg: [25, 40]
      theta3_deg: [-115, -5]
stop: {time: 1}
output: {sample_period: 0.01}
