model: {type: joint_actuator, driver: {error_gain: 1e400}}
command: {type: move_list, moves_rev: [0.25]}
stop: {time: 4}
