// Loads the installed example config and runs one leader cycle: proves that headers,
// library and example configs are all installed where the package config says.
#include <cstdio>
#include <string>

#include "formation/config/load_formation_config.h"
#include "formation/control/formation_controller.h"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const formation::FormationConfig config = formation::load_formation_config(argv[1]);
  formation::FormationController leader(config, config.formation.leader);
  formation::ControlInput input;
  input.team.resize(config.formation.robot_count());
  for (std::size_t k = 0; k < input.team.size(); ++k) {
    formation::RobotState state;
    state.T_world_robot.translation_m = config.shape_offsets_leader_m[k];
    input.team[k] = state;
  }
  input.own = *input.team[config.formation.leader];
  input.attraction.force_world_N = {20.0, 0.0};
  formation::ControlOutput out;
  for (int k = 0; k < 10; ++k) {
    input.now_s = 0.1 * k;
    for (auto& mate : input.team) mate->stamp_s = input.now_s;
    leader.step(input, &out);
  }
  std::printf("consumer: v = %.3f m/s\n", out.command.linear_mps);
  return out.command.linear_mps > 0.0 ? 0 : 1;
}
