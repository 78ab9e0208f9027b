# Drop height 0-1 m (the C++ droptest's argument range), K 500, D 50, 10 ms.
extends: base/droptest.yaml
name: drop_height
sweep:
  grid:
    model.initial.drop_height: {linspace: [0, 1, 11]}
