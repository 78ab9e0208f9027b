model: {type: joint_actuator}
command: {type: move_list, moves_rev: [0.25]}
stop: {time: 4}
sweep:
  cases: {model.driver.error_gain: 1}
