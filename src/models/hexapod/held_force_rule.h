// What force and moment the held scheme holds over an update, a part
// behind this interface (docs/model.md "Hexapod, force schemes"): the
// listing holds the pinned legs' forces as they are at the update
// (ListingHold, `leg_forces: held`); ImplicitDamping (implicit_damping.h,
// `leg_forces: held_implicit`) holds what they become over the update when
// their rate-dependent part follows the body's new velocities.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "models/hexapod/hexapod_state.h"
#include "models/hexapod/pinned_leg.h"
#include "models/hexapod/rotor_inertia.h"

namespace aquasim::hexapod {

class HeldForceRule {
 public:
  virtual ~HeldForceRule() = default;
  // At the start of an update, before the legs.
  virtual void Begin() {}
  // A leg that stays pinned over the update, with its forces applied.
  virtual void AddPinnedLeg(int, const PinnedLeg&, const DriveState&) {}
  // With rotor inertia: the body's mass matrix with the pinned legs'
  // added mass at this update (before Finish).
  virtual void SetAddedMass(const Matrix6d&) {}
  // The held force and moment (body frame), from their sums at the update.
  virtual void Finish(const Eigen::VectorXd&, Eigen::Vector3d&, Eigen::Vector3d&) const {}
  // The period over which rate-dependent torques are taken implicitly
  // (0: explicitly, as the listing): a free rotor's too.
  virtual double ImplicitPeriod() const { return 0.0; }
  // A rule of the same kind, for trying out what another set of pinned
  // legs would hold.
  virtual std::unique_ptr<HeldForceRule> Another() const = 0;
};

// The listing's rule: the sums at the update, held as they are.
class ListingHold final : public HeldForceRule {
 public:
  std::unique_ptr<HeldForceRule> Another() const override {
    return std::make_unique<ListingHold>();
  }
};

}  // namespace aquasim::hexapod
