model: {driver: {}}
command: {type: move_list}
stop: {time: 4}
