// The commander of the drop test: every leg holds the default stance
// angles (θ1, θ2, θ3) all the time (docs/model.md "Hexapod, commands").
#pragma once

#include <memory>

#include "models/hexapod/command_params.h"
#include "models/hexapod/commander.h"

namespace aquasim::hexapod {

class HoldStance final : public Commander {
 public:
  explicit HoldStance(const Eigen::Vector3d& stance) : stance_(stance) {}
  Eigen::Vector3d Orders(int, double, const LegState&) const override { return stance_; }
  bool OrdersDependOnTime() const override { return false; }
  Eigen::Vector3d OrderRates(int, double, const LegState&) const override {
    return Eigen::Vector3d::Zero();
  }

 private:
  Eigen::Vector3d stance_;
};

inline CommanderDeclarations Declarations(const HoldStanceParams&) { return {"joint_orders"}; }

inline std::unique_ptr<Commander> MakeCommander(const HoldStanceParams&,
                                                const CommanderSetting& setting) {
  return std::make_unique<HoldStance>(setting.default_angles);
}

}  // namespace aquasim::hexapod
