model: *nothing
stop: {time: 4}
