# Integrator study on the Figure 6.5b run: Euler at 1, 0.5, 0.2 and 0.1 ms
# (1 to 10 steps per 1 ms control period: in the sampled controller form a
# step longer than the control period would change the controller, not the
# integrator) and CVODE BDF at rtol 1e-4 ... 1e-10, against a reference at
# rtol 1e-12 (the last case). analysis/plot_work_precision.py draws error
# against wall time and against right-hand-side evaluations.
extends: ../thesis/fig6_5b.yaml
name: integrators
output:
  sample_period: 0.01
  signals: [joint_position, motor_speed]
sweep:
  cases:
    - {integrator: {type: euler, substeps: 1}}
    - {integrator: {type: euler, substeps: 2}}
    - {integrator: {type: euler, substeps: 5}}
    - {integrator: {type: euler, substeps: 10}}
    - {integrator: {type: cvode, rtol: 1.0e-4, atol: 1.0e-7}}
    - {integrator: {type: cvode, rtol: 1.0e-6, atol: 1.0e-9}}
    - {integrator: {type: cvode, rtol: 1.0e-8, atol: 1.0e-11}}
    - {integrator: {type: cvode, rtol: 1.0e-10, atol: 1.0e-13}}
    - {integrator: {type: cvode, rtol: 1.0e-12, atol: 1.0e-14}}
