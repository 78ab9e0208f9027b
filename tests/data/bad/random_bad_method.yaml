model: {type: joint_actuator}
command: {type: move_list, moves_rev: [0.25]}
stop: {time: 4}
sweep:
  random: {count: 5, method: sobol, parameters: {model.driver.error_gain: [1, 2]}}
