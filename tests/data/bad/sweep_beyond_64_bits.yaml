model: {type: joint_actuator}
command: {type: move_list, moves_rev: [0.25]}
stop: {time: 4}
sweep:
  grid:
    model.driver.error_gain: {linspace: [1, 2, 65536]}
    model.driver.velocity_gain: {linspace: [1, 2, 65536]}
    model.driver.current_gain: {linspace: [1, 2, 65536]}
    model.load.inertia: {linspace: [1, 2, 65536]}
