model: {type: joint_actuator, driver: {error_gain: .inf}}
command: {type: move_list}
stop: {time: 4}
