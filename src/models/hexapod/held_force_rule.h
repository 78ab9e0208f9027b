// What force and moment the held scheme holds over an update, a part
// behind this interface (docs/model.md "Hexapod, force schemes"): the
// listing holds the pinned legs' forces as they are at the update
// (ListingHold, `leg_forces: held`); ImplicitDamping (implicit_damping.h,
// `leg_forces: held_implicit`) holds what they become over the update when
// their rate-dependent part follows the body's new velocities.
#pragma once

#include <Eigen/Core>

#include "models/hexapod/hexapod_state.h"
#include "models/hexapod/pinned_leg.h"

namespace aquasim::hexapod {

class HeldForceRule {
 public:
  virtual ~HeldForceRule() = default;
  // At the start of an update, before the legs.
  virtual void Begin() {}
  // A leg that stays pinned over the update, with its forces applied.
  virtual void AddPinnedLeg(int, const PinnedLeg&, const DriveState&) {}
  // The held force and moment (body frame), from their sums at the update.
  virtual void Finish(const Eigen::VectorXd&, Eigen::Vector3d&, Eigen::Vector3d&) const {}
};

// The listing's rule: the sums at the update, held as they are.
class ListingHold final : public HeldForceRule {};

}  // namespace aquasim::hexapod
