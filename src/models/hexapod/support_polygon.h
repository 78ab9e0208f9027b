// The static stability margin of a stance (docs/model.md "Hexapod, walking
// metrics"; McGhee and Frank's stability margin): the distance from the
// centre of mass's ground projection to the nearest edge of the support
// polygon, the convex hull of the feet on the ground, positive inside,
// negative outside. Fewer than three feet make no polygon: the margin is
// minus the distance to the nearest foot or foot-to-foot segment (never
// positive), and NaN without feet. Horizontal world coordinates [m].
#pragma once

#include <Eigen/Core>
#include <vector>

namespace aquasim::hexapod {

double StabilityMargin(std::vector<Eigen::Vector2d> feet, const Eigen::Vector2d& centre);

}  // namespace aquasim::hexapod
