# The same 100 drops as drops_euler.yaml with the legs' forces continuous in
# the state and CVODE (BDF, rtol 1e-6): touchdowns and releases located as
# events; the metrics and samples on the 10 ms grid.
extends: drops_euler.yaml
name: peer_drops_cvode
model:
  leg_forces: continuous
  update_period: 0.01
integrator: {type: cvode, rtol: 1.0e-6, atol: 1.0e-7}
