#pragma once
// One comparison for the tests that hold two ways of verifying a run against each other:
// the verdict, the first contact and every minimum, to the bit.

#include <gtest/gtest.h>

#include "harness/run/run_result.h"

namespace harness::testing {

inline void expect_same_verdict_and_minima(const RunResult& a, const RunResult& b) {
  ASSERT_EQ(a.collision_free, b.collision_free) << a.collision_description << " / " << b.collision_description;
  EXPECT_EQ(a.collision_description, b.collision_description);
  EXPECT_EQ(a.min_clearance_m, b.min_clearance_m);
  EXPECT_EQ(a.min_clearance_time_s, b.min_clearance_time_s);
  EXPECT_EQ(a.min_clearance_robot, b.min_clearance_robot);
  EXPECT_EQ(a.min_clearance_where_m, b.min_clearance_where_m);
  EXPECT_EQ(a.min_inter_robot_distance_m, b.min_inter_robot_distance_m);
  ASSERT_EQ(a.robots.size(), b.robots.size());
  for (std::size_t k = 0; k < a.robots.size(); ++k) {
    EXPECT_EQ(a.robots[k].min_clearance_m, b.robots[k].min_clearance_m) << "robot " << k;
  }
}

}  // namespace harness::testing
