#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "formation/control/control_cycle_config.h"
#include "formation/control/formation_controller.h"
#include "formation/control/leader_attraction.h"

namespace formation {

/// One robot's whole cycle, as the Player driver, the harness and the kinematic loop all
/// run it: for the leader, the fresh-scan rule (leader_scan_if_fresh) and its attraction
/// source's G_L, then the FormationController.
class RobotCycle {
 public:
  /// `config` from the config loader; `self` < robot count. The leader needs its G_L
  /// source `attraction`; a follower takes none (std::invalid_argument otherwise).
  RobotCycle(const ControlCycleConfig& config, RobotIndex self, std::unique_ptr<LeaderAttraction> attraction);

  /// Runs one cycle on `input` (its sensor and radio data at input->now_s). For the leader
  /// the scan is withheld once stale and the attraction is computed here, both written
  /// into `input`. Returns the output, valid until the next step.
  const ControlOutput& step(ControlInput* input);

  bool is_leader() const { return controller_.is_leader(); }
  /// The leader's attraction source (set_goal, clear_goal); null for a follower.
  LeaderAttraction* attraction() { return attraction_.get(); }
  const LeaderAttraction* attraction() const { return attraction_.get(); }
  /// The leader's last attraction status (kNoGoal for a follower or before any cycle).
  AttractionStatus attraction_status() const { return status_; }
  /// The leader's plan, when its source plans.
  std::optional<PlanView> plan() const { return attraction_ ? attraction_->plan() : std::nullopt; }
  /// The leader's plan's waypoints, world [m] (LeaderAttraction::plan_path_world_m).
  std::vector<Eigen::Vector2d> plan_path_world_m() const {
    return attraction_ ? attraction_->plan_path_world_m() : std::vector<Eigen::Vector2d>{};
  }
  const FormationController& controller() const { return controller_; }
  const ControlOutput& output() const { return output_; }

 private:
  FormationController controller_;
  std::unique_ptr<LeaderAttraction> attraction_;
  InputCheckOptions input_options_;
  AttractionStatus status_ = AttractionStatus::kNoGoal;
  ControlOutput output_;
};

}  // namespace formation
