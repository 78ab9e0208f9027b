// The static stability margin (see support_polygon.h).
#include "models/hexapod/support_polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace aquasim::hexapod {
namespace {

double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// Distance from p to the segment ab.
double SegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double u = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + u * ab - p).norm();
}

// The convex hull, counter-clockwise, collinear points dropped (Andrew's
// monotone chain).
std::vector<Eigen::Vector2d> Hull(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a[0] < b[0] || (a[0] == b[0] && a[1] < b[1]);
  });
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && Cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && Cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k > 1 ? k - 1 : k);
  return hull;
}

}  // namespace

double StabilityMargin(std::vector<Eigen::Vector2d> feet, const Eigen::Vector2d& centre) {
  if (feet.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::vector<Eigen::Vector2d> hull = Hull(std::move(feet));
  const std::size_t n = hull.size();
  double nearest = std::numeric_limits<double>::infinity();
  bool inside = n >= 3;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d& b = hull[(i + 1) % n];
    nearest = std::min(nearest, n == 1 ? (a - centre).norm() : SegmentDistance(centre, a, b));
    if (n >= 3 && Cross(a, b, centre) <= 0) inside = false;
  }
  return inside ? nearest : -nearest;
}

}  // namespace aquasim::hexapod
