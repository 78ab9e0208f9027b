model: {type: joint_actuator}
command: {type: move_list, moves_rev: [0.25]}
integrator: {type: cvode, rtol: -1}
stop: {time: 4}
