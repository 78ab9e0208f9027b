# Base of the extends tests: a complete experiment.
model:
  type: joint_actuator
  driver:
    error_gain: 150
    velocity_gain: 5
command:
  type: move_list
  moves_rev: [0.25]
stop:
  time: 4
