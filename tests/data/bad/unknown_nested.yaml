model: {type: joint_actuator, motor: {inertial: 1}}
command: {type: move_list}
stop: {time: 4}
