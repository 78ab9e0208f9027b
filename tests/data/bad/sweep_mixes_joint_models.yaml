name: sweep_mixes_joint_models
model:
  type: hexapod
  update_period: 0.001
stop: {time: 1}
output: {sample_period: 0.01}
sweep:
  cases:
    - {model.joints: {type: spring_damper}}
    - {model.joints: {type: servo}}
