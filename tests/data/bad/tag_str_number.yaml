model: {type: joint_actuator, driver: {error_gain: !!str 120}}
command: {type: move_list, moves_rev: [0.25]}
stop: {time: 4}
