model: {type: joint_actuator}
command: {type: move_list, moves_rev: [0.25]}
stop: {time: 4}
integrator: {type: euler, substeps: 0x4}
