# The end-to-end peer study (docs/performance.md, "Against the peers"): 100
# drops of the C++ droptest robot (K 500, D 50) from 0-1 m, 10 s each, the
# semi-implicit Euler update at 1 ms, every signal sampled every 10 ms.
# bench/compare_peers.sh runs it against the MuJoCo peer (mujoco_drops.c).
extends: ../../experiments/studies/base/droptest.yaml
name: peer_drops_euler
model:
  update_period: 0.001
output:
  sample_period: 0.01
sweep:
  grid:
    model.initial.drop_height: {linspace: [0, 1, 100]}
