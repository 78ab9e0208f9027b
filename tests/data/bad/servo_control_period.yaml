name: servo_control_period
model:
  type: hexapod
  update_period: 0.0003
  joints: {type: servo, control_period: 0.001}
stop: {time: 1}
output: {sample_period: 0.03}
