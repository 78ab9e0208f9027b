// The kinds of ground, by name: each kind is one file (the class) and one
// registration line in ground_registry.cc (or, for a kind only a test uses,
// in the test). The flat plane is "flat".
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "models/hexapod/ground.h"

namespace aquasim::hexapod {

// Numeric parameters of a ground kind, by name (SI).
using GroundParameters = std::map<std::string, double>;
using GroundFactory = std::function<std::unique_ptr<Ground>(const GroundParameters&)>;

// Registers `factory` under `name`; returns true (for static registration).
bool RegisterGround(const std::string& name, GroundFactory factory);
// A ground of kind `name`; std::invalid_argument for an unknown kind.
std::unique_ptr<Ground> MakeGround(const std::string& name,
                                   const GroundParameters& parameters = {});
std::vector<std::string> GroundKinds();

}  // namespace aquasim::hexapod
