# A 100-run gait study for the parallel-efficiency benchmark (issue 16):
# the tripod walk of experiments/walking/tripod_flat.yaml, 10 s each, over
# 100 forward speeds from 1 to 10 cm/s; every signal every 0.1 s. Run with
# -j 1 and -j 2 (bench/run_benchmarks.sh): efficiency = t1 / (2 t2).
extends: ../../experiments/walking/tripod_flat.yaml
name: gait_study_100
model:
  joints:
    gait: {stride_length: 0, cycle_time: 3}
stop:
  time: 10
output:
  sample_period: 0.1
sweep:
  grid:
    model.joints.gait.forward_speed: {linspace: [0.01, 0.1, 100]}
