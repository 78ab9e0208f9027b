model: {type: joint_actuator}
command: {type: move_list, moves_rev: [0.25]}
stop: {time: soon}
