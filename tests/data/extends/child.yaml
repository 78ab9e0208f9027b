# Extends base.yaml: overrides one driver gain, keeps the other.
extends: base.yaml
model:
  driver:
    velocity_gain: 3
