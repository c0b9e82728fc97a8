#include "formation/control/robot_cycle.h"

#include <stdexcept>

namespace formation {

RobotCycle::RobotCycle(const ControlCycleConfig& config, RobotIndex self, std::unique_ptr<LeaderAttraction> attraction)
    : controller_(config, self), attraction_(std::move(attraction)), input_options_(config.controller.inputs) {
  if (controller_.is_leader() != (attraction_ != nullptr)) {
    throw std::invalid_argument(controller_.is_leader() ? "RobotCycle: the leader needs an attraction source"
                                                        : "RobotCycle: a follower takes no attraction source");
  }
}

const ControlOutput& RobotCycle::step(ControlInput* input) {
  input->attraction = Attraction{};
  // A leader whose own state is not finite brakes (InputCheck); its source is not asked.
  if (attraction_ && input->own.is_finite()) {
    // A leader's planner gets no scan once the laser has gone quiet, and asks to stop
    // (kNoScan); a follower judges its scan's age itself.
    input->scan = leader_scan_if_fresh(input->scan, input->now_s, input_options_);
    input->attraction = attraction_->compute(input->own, input->scan, input->now_s);
    status_ = input->attraction.status;
  }
  controller_.step(*input, &output_);
  return output_;
}

}  // namespace formation
