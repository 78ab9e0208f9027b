# Over a step: the ground 1.3 m ahead steps down or up by -15 cm to +60 cm;
# then a 10 cm-wide ditch 10 cm deep, and one 3 m wide and 1 m deep. The
# tripod at 5 cm/s plans its footholds on the surface and its body over the
# feet's mean ground, so steps the legs can reach are walked (the legs
# reach 0.5 to 1.54 m from their knee joints); the 0.6 m step puts a
# foothold out of reach and the deep ditch leaves the feet reaching down
# for ground that is not there: those runs fail with the reason.
extends: base/servo_walk.yaml
name: step
description: Tripod gait over steps of -15 to +60 cm and two ditches
model:
  ground: {type: step, height: 0.05, distance: 1.3, direction_deg: 0, width: 0}
stop:
  time: 30
sweep:
  cases:
    - {model.ground.height: -0.15}
    - {model.ground.height: -0.05}
    - {model.ground.height: 0.05}
    - {model.ground.height: 0.15}
    - {model.ground.height: 0.3}
    - {model.ground.height: 0.6}
    - {model.ground.height: -0.1, model.ground.width: 0.1}
    - {model.ground.height: -1.0, model.ground.width: 3.0}
