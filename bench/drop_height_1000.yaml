# Drop-test sweep benchmark: 1 000 drop heights 0-1 m, K 500, D 50, 10 ms
# updates, 10 s simulated each, every signal every 0.1 s.
extends: ../experiments/studies/base/droptest.yaml
name: drop_height_1000
sweep:
  grid:
    model.initial.drop_height: {linspace: [0, 1, 1000]}
