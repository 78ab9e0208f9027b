model: {type: joint_actuator}
command: {type: move_list}
stop: {time: 4}
name: "ÿþ"
