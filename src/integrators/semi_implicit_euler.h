// The semi-implicit (symplectic) Euler step of the hexapod listing's
// update_aquarobot (Appendix D): with accelerations from the present state
// (the leg forces held over the update), the velocities first,
//   v ← v + h·v̇(t, x),
// then the configuration moved with the new velocities (for a rigid body:
// H ← H·T(h·ω, h·v)). A model whose state has this partition says so
// (ContinuousSystem::Mechanical): `integrator: {type: euler}` then steps it
// this way, and `semi_implicit_euler` names it.
#pragma once

#include <memory>
#include <stdexcept>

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

// The semi-implicit step named as such, for a model with a mechanical
// partition (the loader refuses it for others).
struct SemiImplicitEulerConfig : FixedSteps {
  static constexpr const char* kType = "semi_implicit_euler";
  static constexpr const char* kDoc =
      "fixed-step semi-implicit (symplectic) Euler, velocities first, then the configuration "
      "with the new velocities (the hexapod listing's update): for a model whose state has "
      "velocities apart from its configuration (the hexapod with held or held_implicit leg "
      "forces), `substeps` steps per control period";
  template <class A>
  void Visit(A& a) {
    VisitSubsteps(a, "steps per control period (dt = T_c/substeps)");
  }
  std::unique_ptr<Integrator> Build(ContinuousSystem& system) const;
};

class SemiImplicitEuler final : public Integrator {
 public:
  SemiImplicitEuler(MechanicalSystem& system, int substeps);
  // `system` is the ContinuousSystem face of the same model (unused; a
  // mechanical system's contacts change at its ticks: no guards).
  using Integrator::Advance;
  void Advance(ContinuousSystem& system, double t0, double t1, Eigen::VectorXd& x,
               IntegratorStats& stats, bool rhs_changed, RootHandler& roots) override;

 private:
  MechanicalSystem& mechanical_;
  int substeps_;
  Eigen::VectorXd rates_;
};

}  // namespace aquasim::integrators
