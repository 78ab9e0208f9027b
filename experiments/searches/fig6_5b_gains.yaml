# Is 150/5/0.5 optimal? The gains G_e, G_v, G_i that finish Figure 6.5b's
# move list soonest (sequence_time) with no overshoot on any move, by NLopt's
# COBYLA from the thesis's gains and from three seeded starts.
extends: ../thesis/fig6_5b.yaml
name: fig6_5b_gains
description: Gains minimising Figure 6.5b's sequence time with no overshoot
output:
  signals: [joint_position, source_voltage]
search:
  minimize:
    metric: sequence_time
    parameters:
      model.driver.error_gain: [50, 400]
      model.driver.velocity_gain: [0.5, 20]
      model.driver.current_gain: [0.05, 2]
    start:
      model.driver.error_gain: 150
      model.driver.velocity_gain: 5
      model.driver.current_gain: 0.5
    constraints:
      - {metric: overshoot_percent, at_most: 0}
    method: cobyla
    starts: 4
    seed: 1994
    budget: 80
    tolerance: 0.001
