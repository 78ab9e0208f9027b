model:
  type: hexapod
  initial: {drop_height: 2.0, pitch_rate: 150}
stop: {time: 2}
