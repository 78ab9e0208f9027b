model: {type: joint_actuator}
command: {type: move_list, moves_rev: [0.25]}
stop: {time: 4}
sweep:
  grid:
    model.driver.error_gain: [100, 150]
  zip:
    model.driver.error_gain: [120, 130]
