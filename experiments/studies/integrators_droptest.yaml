# Integrator study on the C++ droptest (K 500, D 50, level, from the
# touching height, 10 s) with the legs' forces continuous in the state and
# touchdown and release located as events (model.leg_forces: continuous):
# Euler at dt = 50, 20, 10, 5, 1 and 0.1 ms (2 ... 1000 steps per 100 ms
# sample) and CVODE BDF at rtol 1e-4 ... 1e-10 (atol rtol/10: metres and m/s
# of order 1), against a reference at rtol 1e-12 (the last case). The
# listing's held-force scheme is a different discretisation (its error is
# that of the update period, see update_period.yaml). Error: the body's
# height; analysis/plot_work_precision.py draws the work-precision diagram.
extends: base/droptest.yaml
name: integrators_droptest
model:
  leg_forces: continuous
  update_period: 0.1
output:
  sample_period: 0.1
  signals: [height, roll, pitch, leg1_force_z, leg1_contact]
sweep:
  cases:
    - {integrator: {type: euler, substeps: 2}}
    - {integrator: {type: euler, substeps: 5}}
    - {integrator: {type: euler, substeps: 10}}
    - {integrator: {type: euler, substeps: 20}}
    - {integrator: {type: euler, substeps: 100}}
    - {integrator: {type: euler, substeps: 1000}}
    - {integrator: {type: cvode, rtol: 1.0e-4, atol: 1.0e-5}}
    - {integrator: {type: cvode, rtol: 1.0e-6, atol: 1.0e-7}}
    - {integrator: {type: cvode, rtol: 1.0e-8, atol: 1.0e-9}}
    - {integrator: {type: cvode, rtol: 1.0e-10, atol: 1.0e-11}}
    - {integrator: {type: cvode, rtol: 1.0e-12, atol: 1.0e-13}}
