model: {type: joint_actuator, gear: {ratio: 0}}
command: {type: move_list}
stop: {time: 4}
