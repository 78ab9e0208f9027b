model: {type: hexapod, body: {mass: -500}}
stop: {time: 1}
