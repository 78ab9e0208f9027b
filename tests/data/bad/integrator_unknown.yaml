model: {type: joint_actuator}
command: {type: move_list, moves_rev: [0.25]}
integrator: {type: runge_kutta}
stop: {time: 4}
