// Unit conversions between SI and the units the thesis and its users quote
// (revolutions, RPM, degrees). Everything inside aquasim is SI.
#pragma once

#include <numbers>

namespace aquasim::units {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kRadPerRev = 2.0 * kPi;
inline constexpr double kRadPerSecPerRpm = kPi / 30.0;
inline constexpr double kRadPerDeg = kPi / 180.0;

constexpr double RevToRad(double rev) { return rev * kRadPerRev; }
constexpr double RadToRev(double rad) { return rad / kRadPerRev; }
constexpr double RpmToRadPerSec(double rpm) { return rpm * kRadPerSecPerRpm; }
constexpr double RadPerSecToRpm(double w) { return w / kRadPerSecPerRpm; }

}  // namespace aquasim::units
