# The update step 10-50 ms (the C++ argument range) with the C++ defaults:
# where the listing's semi-implicit update stays stable.
extends: base/droptest.yaml
name: update_period
sweep:
  grid:
    model.update_period: [0.01, 0.02, 0.025, 0.05]
