model:
  type: hexapod
  joints: {type: servo, control_period: 0.001, gait: {pattern: tripod, forward_speed: 0.05, stride_length: 0.2}}
  update_period: 0.001
  leg_forces: held_implicit
  ground: {type: height_map, file: fuzz_maps/flat.csv, spacing: 0.1, origin_x: -0.1, origin_y: -0.1}
stop: {time: 0.2}
sweep:
  grid:
    model.ground.file: [fuzz_maps/flat.csv, fuzz_maps/bad.csv, fuzz_maps/huge.h5]
