# Initial roll and pitch (the thesis: "it may be tilted, but not so much
# that it does not land on its feet"), from 0.1 m.
extends: base/droptest.yaml
name: tilt
model:
  initial: {drop_height: 0.1}
stop:
  time: 20
sweep:
  grid:
    model.initial.roll_deg: [0, 3, 6, 9, 12, 20]
    model.initial.pitch_deg: [0, 5, 10]
