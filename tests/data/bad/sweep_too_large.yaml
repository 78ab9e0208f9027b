model: {type: joint_actuator}
command: {type: move_list, moves_rev: [0.25]}
stop: {time: 4}
sweep:
  grid:
    model.driver.error_gain: {linspace: [1, 2, 2000]}
    model.driver.velocity_gain: {linspace: [1, 2, 1000]}
