model: {type: joint_actuator, motor: {brush_drop_max: 50}}
command: {type: move_list}
stop: {time: 4}
