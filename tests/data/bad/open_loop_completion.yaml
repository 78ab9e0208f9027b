model: {type: joint_actuator}
command: {type: open_loop, source_voltage: 5}
stop: {time: 4, at_completion: true}
