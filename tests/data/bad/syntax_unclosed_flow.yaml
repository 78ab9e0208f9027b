model: {type: joint_actuator
stop: {time: 1}
