model: {type: joint_actuator}
command: {type: move_list, moves_rev: [0.25]}
stop: {time: 4}
sweep:
  zip:
    model.driver.error_gain: [1, 2]
    model.driver.velocity_gain: [1]
