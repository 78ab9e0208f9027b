model: {type: joint_actuator, driver: 5}
command: {type: move_list}
stop: {time: 4}
