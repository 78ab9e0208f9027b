name: servo_trajectory_times
model:
  type: hexapod
  update_period: 0.0001
  joints:
    type: servo
    trajectory:
      times: [1, 3, 2]
      theta1_deg: [0, 0, 0]
      theta2_deg: [25, 40, 25]
      theta3_deg: [-115, -130, -115]
stop: {time: 1}
output: {sample_period: 0.01}
