model: {type: hexapod}
command: {type: move_list}
stop: {time: 4}
