model:
  type: joint_actuator
  driver: {error_gain: 1, error_gain: 2}
command: {type: move_list}
stop: {time: 4}
