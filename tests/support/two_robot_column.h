#pragma once

#include "formation/config/load_formation_config.h"

namespace formation::testing {

/// A leader and one follower 1.2 m behind it, linked, every other key the default: the
/// smallest formation a user writes.
inline FormationConfig two_robot_column() {
  return parse_formation_config(R"(
formation:
  robots: [leader, follower]
  leader: leader
  shape: {leader: [0, 0], follower: [-1.2, 0]}
  links: [{robots: [leader, follower]}]
)", "column.yaml");
}

}  // namespace formation::testing
