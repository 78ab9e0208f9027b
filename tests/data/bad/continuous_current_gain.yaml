name: continuous_current_gain
model:
  type: joint_actuator
  controller: continuous
  driver: {current_gain: 1.2}
command: {type: move_list, moves_rev: [0.25]}
stop: {time: 1}
output: {sample_period: 0.01}
