// The registry of ground kinds (see ground_registry.h).
#include "models/hexapod/ground_registry.h"

#include <mutex>
#include <stdexcept>

#include "models/hexapod/flat_ground.h"

namespace aquasim::hexapod {
namespace {

struct Registry {
  std::mutex mutex;
  std::map<std::string, GroundFactory> factories;
};

Registry& TheRegistry() {
  static Registry registry;
  return registry;
}

// The built-in kinds, one line each.
const bool kFlat =
    RegisterGround("flat", [](const GroundParameters&) { return std::make_unique<FlatGround>(); });

}  // namespace

bool RegisterGround(const std::string& name, GroundFactory factory) {
  Registry& registry = TheRegistry();
  const std::lock_guard<std::mutex> lock(registry.mutex);
  registry.factories[name] = std::move(factory);
  return true;
}

std::unique_ptr<Ground> MakeGround(const std::string& name, const GroundParameters& parameters) {
  (void)kFlat;
  GroundFactory factory;
  {
    Registry& registry = TheRegistry();
    const std::lock_guard<std::mutex> lock(registry.mutex);
    const auto it = registry.factories.find(name);
    if (it == registry.factories.end())
      throw std::invalid_argument("no ground kind '" + name + "'");
    factory = it->second;
  }
  return factory(parameters);
}

std::vector<std::string> GroundKinds() {
  Registry& registry = TheRegistry();
  const std::lock_guard<std::mutex> lock(registry.mutex);
  std::vector<std::string> names;
  for (const auto& [name, factory] : registry.factories) names.push_back(name);
  return names;
}

}  // namespace aquasim::hexapod
