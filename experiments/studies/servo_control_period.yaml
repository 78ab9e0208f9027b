# The servo hexapod's drivers sampled every 0.1, 0.2, 0.5 and 1 ms (the
# bench model's period) with the legs' forces updated every 0.1 ms, a
# 0.1 m drop: how slow sampling makes the foot forces ring (contact
# changes, peak forces), the reason the servo studies sample at 0.1 ms.
extends: base/servo_droptest.yaml
name: servo_control_period
sweep:
  grid:
    model.joints.control_period: [0.0001, 0.0002, 0.0005, 0.001]
