model: {type: joint_actuator}
command: {type: move_list, moves_rev: [0.25], move_timeout: 5}
stop: {time: 8}
sweep:
  grid:
    model.driver.current_gain: [0.5, 6]
