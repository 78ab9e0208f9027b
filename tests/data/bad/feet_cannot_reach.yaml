model: {type: hexapod, initial: {roll_deg: 80}}
stop: {time: 10}
