# The crash-safety sweep cut to 160 runs (4 error gains) for the sanitizer
# pass, where every run is about ten times slower.
extends: kill_sweep.yaml
sweep:
  grid:
    model.driver.error_gain: {linspace: [100, 250, 4]}
