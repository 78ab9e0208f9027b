# Figure 6.5b's move list (G_e 150, G_v 5, G_i 0.5) with the continuous
# (analog) controller and CVODE, Adams with fixed-point iteration at rtol
# 1e-6: the end-to-end peer of scipy_fig6_5b.py (SciPy solve_ivp, LSODA).
# The control period is only the grid of metrics and samples here;
# bench/compare_peers.sh also runs it at a 10 ms grid.
extends: ../../experiments/thesis/fig6_5b.yaml
name: peer_fig6_5b_continuous
model:
  controller: continuous
command: {entry_rate: 15}  # the 1 ms listing's 0.015 rev a tick, whatever the grid
integrator: {type: cvode, method: adams, nonlinear_solver: fixed_point, rtol: 1.0e-6, atol: 1.0e-9}
