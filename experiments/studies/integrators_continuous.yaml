# Integrator study on the Figure 6.5b run in the continuous (analog)
# controller form of docs/model.md (current loop solved exactly, orders
# entered as a ramp, completion located as an event): the right-hand side no
# longer jumps every control period, so Euler's step is free of the
# controller and CVODE steps through whole moves. The control period (100 ms)
# is only the grid of metrics and samples here. Euler at dt = 50, 20, 10, 5,
# 1 and 0.1 ms (2 ... 1000 steps per 100 ms) and CVODE BDF at rtol 1e-4 ...
# 1e-10, against a reference at rtol 1e-12 (the last case).
# analysis/plot_work_precision.py draws error against wall time and RHS
# evaluations; docs/performance.md compares it with the sampled form
# (integrators.yaml).
extends: ../thesis/fig6_5b.yaml
name: integrators_continuous
model:
  controller: continuous
  control_period: 0.1
output:
  sample_period: 0.1
  signals: [joint_position, motor_speed]
sweep:
  cases:
    - {integrator: {type: euler, substeps: 2}}
    - {integrator: {type: euler, substeps: 5}}
    - {integrator: {type: euler, substeps: 10}}
    - {integrator: {type: euler, substeps: 20}}
    - {integrator: {type: euler, substeps: 100}}
    - {integrator: {type: euler, substeps: 1000}}
    - {integrator: {type: cvode, rtol: 1.0e-4, atol: 1.0e-7}}
    - {integrator: {type: cvode, rtol: 1.0e-6, atol: 1.0e-9}}
    - {integrator: {type: cvode, rtol: 1.0e-8, atol: 1.0e-11}}
    - {integrator: {type: cvode, rtol: 1.0e-10, atol: 1.0e-13}}
    - {integrator: {type: cvode, rtol: 1.0e-12, atol: 1.0e-14}}
