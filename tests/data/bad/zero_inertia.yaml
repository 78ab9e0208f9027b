model: {type: joint_actuator, motor: {inertia: 0}}
command: {type: move_list}
stop: {time: 4}
