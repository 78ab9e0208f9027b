model: {type: joint_actuator}
command: {type: move}
stop: {time: 4}
