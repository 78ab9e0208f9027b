model: {type: joint_actuator, driver: {error_gain: .nan}}
command: {type: move_list}
stop: {time: 4}
