model: {type: joint_actuator, control_period: 1.0e-7}
command: {type: move_list, moves_rev: [1]}
stop: {time: 1.0e4}
output: {sample_period: 1.0}
