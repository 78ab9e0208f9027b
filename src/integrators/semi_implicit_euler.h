// The semi-implicit (symplectic) Euler step of the hexapod listing's
// update_aquarobot (Appendix D): with accelerations from the present state
// (the leg forces held over the update), the velocities first,
//   v ← v + h·v̇(t, x),
// then the configuration moved with the new velocities (for a rigid body:
// H ← H·T(h·ω, h·v)). A mechanical model that is integrated this way under
// `integrator: {type: euler}` says so by building this scheme
// (sim::HybridModel::MakeFixedStepIntegrator).
#pragma once

#include "integrators/integrator.h"

namespace aquasim::integrators {

// A system in the form the semi-implicit step needs.
class MechanicalSystem {
 public:
  virtual ~MechanicalSystem() = default;
  // The velocity components are x[VelocityOffset() .. + VelocityCount()).
  virtual int VelocityOffset() const = 0;
  virtual int VelocityCount() const = 0;
  // Their rates at (t, x), VelocityCount() values.
  virtual void VelocityRates(double t, const Eigen::VectorXd& x, double* rates) = 0;
  // Moves the configuration one step of length h with the velocities in x.
  virtual void MoveConfiguration(double h, Eigen::VectorXd& x) const = 0;
};

class SemiImplicitEuler final : public Integrator {
 public:
  SemiImplicitEuler(MechanicalSystem& system, int substeps);
  // `system` is the ContinuousSystem face of the same model (unused).
  void Advance(ContinuousSystem& system, double t0, double t1, Eigen::VectorXd& x,
               IntegratorStats& stats, bool rhs_changed) override;

 private:
  MechanicalSystem& mechanical_;
  int substeps_;
  Eigen::VectorXd rates_;
};

}  // namespace aquasim::integrators
