# Over a step: the ground 1.3 m ahead steps up or down by -15 to +15 cm;
# the tripod at 5 cm/s lifts its feet 8 cm, so a step up beyond that is
# met early by the falling half of a transfer (an early touchdown) and the
# highest fail with the reason. Then a 10 cm-wide ditch 10 cm deep.
extends: base/servo_walk.yaml
name: step
description: Tripod gait over a step of -15 to +15 cm, and a ditch
model:
  ground: {type: step, height: 0.05, distance: 1.3, direction_deg: 0, width: 0}
stop:
  time: 30
sweep:
  cases:
    - {model.ground.height: -0.15}
    - {model.ground.height: -0.05}
    - {model.ground.height: 0.05}
    - {model.ground.height: 0.1}
    - {model.ground.height: 0.15}
    - {model.ground: {type: step, height: -0.1, distance: 1.3, direction_deg: 0, width: 0.1}}
