#pragma once

#include <vector>

#include <Eigen/Core>

#include "formation/control/controller_options.h"
#include "formation/environment/environment_force.h"
#include "formation/environment/scan_pipeline.h"
#include "formation/robot/robot_model.h"
#include "formation/structure/formation_spec.h"
#include "formation/structure/structure_gains.h"

namespace formation {

/// What one robot's control cycle is built from: the formation, the robot, and each
/// stage's options. FormationConfig extends it with what the leader's planner and the
/// harness need; the control layer depends on nothing above it.
struct ControlCycleConfig {
  FormationSpec formation;
  /// The rest shape as robot offsets in the leader's frame [m], when the config gave one
  /// (empty otherwise): GiveWay sizes its box by it, harnesses place robots with it,
  /// reports draw it.
  std::vector<Eigen::Vector2d> shape_offsets_leader_m;
  RobotModel robot;
  StructureGains gains;              ///< StructureStage
  ScanPipelineOptions scan;          ///< EnvironmentStage
  EnvironmentForceOptions environment;  ///< EnvironmentStage
  ControllerOptions controller;      ///< InputCheck, SafetyGovernor, the cycle itself
};

}  // namespace formation
