// The hexapod's named output signals (docs/model.md "Hexapod, signals"),
// declared in order by the parts: the body (body_x, body_y, body_z, height,
// roll, pitch, yaw, u, v, w, p, q, r), per leg n = 1..6 legN_contact (1/0),
// legN_foot_x/y/z (world), legN_force_x/y/z (world ground force on the body
// through the leg), legN_theta1..3, legN_torque1..3, then the joint drive's
// own (servo_drive.h), then the commander's (gait_commander.h). The body's
// and the legs' are fixed lists, their indices found by name at compile
// time; the drive and the commander declare theirs after them
// (hexapod_layout.h, once per experiment).
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "models/hexapod/hexapod_state.h"
#include "sim/signal_layout.h"

namespace aquasim::hexapod {

inline constexpr std::array<sim::SignalSpec, 13> kBodySignals{{
    {"body_x", "m", "world x of the body centre"},
    {"body_y", "m", "world y of the body centre"},
    {"body_z", "m", "world z of the body centre (down)"},
    {"height", "m", "height of the body centre above the ground (-z)"},
    {"roll", "rad", "roll of R = Rz(yaw) Ry(pitch) Rx(roll)"},
    {"pitch", "rad", "pitch"},
    {"yaw", "rad", "yaw"},
    {"u", "m/s", "body-frame velocity, x"},
    {"v", "m/s", "body-frame velocity, y"},
    {"w", "m/s", "body-frame velocity, z (down)"},
    {"p", "rad/s", "roll rate (body x)"},
    {"q", "rad/s", "pitch rate (body y)"},
    {"r", "rad/s", "yaw rate (body z)"},
}};

// Each leg's, named legN_<name>.
inline constexpr std::array<sim::SignalSpec, 13> kLegSignals{{
    {"contact", "1", "1 while the foot is pinned to the ground"},
    {"foot_x", "m", "world x of the foot"},
    {"foot_y", "m", "world y of the foot"},
    {"foot_z", "m", "world z of the foot"},
    {"force_x", "N", "world x of the ground force on the body"},
    {"force_y", "N", "world y of the ground force on the body"},
    {"force_z", "N", "world z of the ground force on the body"},
    {"theta1", "rad", "joint angle"},
    {"theta2", "rad", "joint angle"},
    {"theta3", "rad", "joint angle"},
    {"torque1", "N*m", "joint torque"},
    {"torque2", "N*m", "joint torque"},
    {"torque3", "N*m", "joint torque"},
}};

// The index of body signal `name`, and of leg n's (0-5) signal `name`: the
// body's first, then leg by leg in kLegSignals' order.
constexpr int BodySignal(std::string_view name) { return sim::SignalIndex(kBodySignals, name); }
constexpr int LegSignalsStart(int leg) {
  return static_cast<int>(kBodySignals.size() + kLegSignals.size() * static_cast<std::size_t>(leg));
}
constexpr int LegSignal(int leg, std::string_view name) {
  return LegSignalsStart(leg) + sim::SignalIndex(kLegSignals, name);
}
// A leg's three signals of a kind (x, y, z or joints 1-3), by name.
constexpr std::array<int, 3> LegTriple(std::string_view a, std::string_view b, std::string_view c) {
  return {sim::SignalIndex(kLegSignals, a), sim::SignalIndex(kLegSignals, b),
          sim::SignalIndex(kLegSignals, c)};
}

// "legN_<name>" for leg `leg` (0-5), e.g. LegSignalName(0, "theta1").
inline std::string LegSignalName(int leg, std::string_view name) {
  return "leg" + std::to_string(leg + 1) + "_" + std::string(name);
}

// Declares the body's and the legs' signals (the first of every hexapod's
// layout, at the indices BodySignal and LegSignal give).
void DeclareBodyAndLegSignals(sim::SignalLayout& layout);

}  // namespace aquasim::hexapod
