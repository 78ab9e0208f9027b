model: {type: joint_actuator, driver: {error_gain: 1e300}}
command: {type: move_list}
stop: {time: 4}
