# The critical update period of the C++ droptest (droptest_update_period.yaml)
# against the spring constant K over the C++ argument range (200-1500
# N*m/rad, D 50): one bisection per K, run in parallel.
extends: droptest_update_period.yaml
name: update_period_vs_stiffness
description: Critical update period of the C++ droptest against K
sweep:
  grid:
    model.joints.stiffness: {linspace: [200, 1500, 14]}
