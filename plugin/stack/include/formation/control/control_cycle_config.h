#pragma once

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
  RobotModel robot;
  StructureGains gains;              ///< StructureStage
  ScanPipelineOptions scan;          ///< EnvironmentStage
  EnvironmentForceOptions environment;  ///< EnvironmentStage
  ControllerOptions controller;      ///< InputCheck, SafetyGovernor, the cycle itself
};

}  // namespace formation
