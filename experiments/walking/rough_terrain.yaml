# Across rough ground from a height map (terrain/rough.csv: a 0.1 m grid,
# 6 x 4 m, heights within +-4 cm, its formula in its header): the
# tripod at 5 cm/s with 8 cm steps plans its footholds on the surface.
extends: base/servo_walk.yaml
name: rough_terrain
description: Tripod gait across a height map
model:
  ground: {type: height_map, file: terrain/rough.csv, spacing: 0.1, origin_x: -1.5, origin_y: -2.0}
stop:
  time: 30
