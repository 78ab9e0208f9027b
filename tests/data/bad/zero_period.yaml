model: {type: joint_actuator, control_period: 0}
command: {type: move_list}
stop: {time: 4}
