# The largest error gain with no overshoot on any move of Figure 6.5b's move
# list at G_v 5, G_i 0.5 (Chapter VI.B: "a gain of 150 resulted in the
# optimum response"). Bisection of G_e to 0.5 (V/pulse units of the driver).
extends: ../thesis/fig6_5b.yaml
name: error_gain_no_overshoot
description: Largest G_e with no overshoot on every move (G_v 5, G_i 0.5)
output:
  signals: [joint_position, position_error, source_voltage]
search:
  bisect:
    parameter: model.driver.error_gain
    bracket: [100, 400]
    accept: {metric: overshoot_percent, at_most: 0}
    tolerance: 0.5
