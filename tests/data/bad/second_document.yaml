model: {type: joint_actuator}
command: {type: move_list, moves_rev: [0.25]}
stop: {time: 4}
---
# a second document, with a syntax error of its own
stop: [
