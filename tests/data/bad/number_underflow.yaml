model: {type: joint_actuator, driver: {error_gain: 1e-400}}
command: {type: move_list, moves_rev: [0.25]}
stop: {time: 4}
