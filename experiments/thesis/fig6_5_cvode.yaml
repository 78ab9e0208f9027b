# fig6_5.yaml integrated with CVODE (BDF, rtol 1e-8) instead of the thesis's
# Euler, to check that no Chapter VI claim is an artefact of the integrator
# (docs/reproduction.md).
extends: fig6_5.yaml
name: fig6_5_cvode
integrator:
  type: cvode
  rtol: 1.0e-8
  atol: 1.0e-10
