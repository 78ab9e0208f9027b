# The thesis tuned the drivers' gains on the bench (a gain of 150 "resulted
# in the optimum response"); here the same error gain G_e in all 18 joints,
# 50-300, while the robot walks the base's tripod gait at 5 cm/s: tracking
# error, currents, clipping and the energy each costs.
extends: base/servo_walk.yaml
name: gains_walking
description: Driver error gain while walking (tripod, 5 cm/s)
sweep:
  zip:
    model.joints.shoulder.error_gain: [50, 100, 150, 200, 300]
    model.joints.knee1.error_gain: [50, 100, 150, 200, 300]
    model.joints.knee2.error_gain: [50, 100, 150, 200, 300]
