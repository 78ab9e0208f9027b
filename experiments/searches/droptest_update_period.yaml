# The critical update period of the C++ droptest (K 500, D 50, feet just
# touching, 20 s): the largest step at which the listing's semi-implicit
# update still lets the robot stand. "Stands" is `energy_rise` at most 1 J:
# the springs and dampers are passive, so after touchdown the total energy
# can only fall; a rise is energy the integration injects (at 10-25 ms it is
# 1e-11 J, rounding; past the boundary tens to thousands of J, long before a
# leg leaves its reach). The time grid rounds to each period's ticks.
extends: ../thesis/droptest_cpp.yaml
name: droptest_update_period
description: Largest update period at which the C++ droptest stands
output:
  sample_period: 0.05
  signals: [height, roll, pitch]
  time_grid: {rounding: nearest}
search:
  bisect:
    parameter: model.update_period
    bracket: [0.01, 0.05]
    accept: {metric: energy_rise, at_most: 1}
    tolerance: 0.0002
