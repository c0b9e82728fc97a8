#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "formation/maps/occupancy_map.h"
#include "harness/run/run_result.h"
#include "harness/sim/oriented_box.h"
#include "harness/sim/walking_person.h"
#include "harness/verify/collision_world.h"

namespace harness {

/// The verification of a run, one physics step at a time: each footprint's clearance to
/// the walls (FCL) and to the people, the distance of every pair of robots, and a
/// continuous check of every motion that the clearances do not already prove clear.
///
/// FCL is asked only where a cheap bound cannot already answer. A clearance measured
/// once, less the farthest any point of the footprint has travelled since
/// (sweep_reach_m), bounds the clearance from below; while that bound stays above the
/// run's minimum so far and above zero, the step can neither touch nor set a new
/// minimum, and the exact query is skipped. The same clearance plus the travel bounds it
/// from above, which lets the query pass over the farther walls. Verdicts and minima are
/// those of querying at every step: `tests/unit/run/motion_verifier_test.cpp` compares
/// the two on random recordings, and `Checking::kExhaustive` queries at every step, for a
/// user to confirm.
class MotionVerifier {
 public:
  enum class Checking {
    kBounded,     ///< skip the queries a bound answers (the default)
    kExhaustive,  ///< every clearance, distance and continuous check at every step
  };

  /// `start` are the robots' footprints at the run's start, `robot_names` their names.
  MotionVerifier(const formation::OccupancyMap& map, const std::vector<OrientedBox>& start,
                 std::vector<std::string> robot_names, Checking checking = Checking::kBounded);

  /// Checks the physics step that moved robot k from `before[k]` to pose `after[k]`,
  /// ending at `time_s` [s] with the people where `people` say at that time; updates the
  /// run's clearances, pair distance and verdict in `result`. With
  /// `exact_clearances`, every robot's clearance is measured, for the recording.
  void check_step(const std::vector<OrientedBox>& before, const std::vector<OrientedBox>& after, double time_s,
                  const std::vector<WalkingPerson>& people, bool exact_clearances, RunResult* result);

  /// Robot k's clearance to walls and people [m] at the last step that measured it.
  double last_clearance_m(std::size_t k) const { return last_clearance_m_[k]; }
  /// Exact FCL queries made so far (clearances and pair distances), and those skipped.
  std::size_t exact_queries() const { return exact_queries_; }
  std::size_t skipped_queries() const { return skipped_queries_; }

 private:
  // A distance measured exactly once, and how far the bodies have moved since [m].
  struct Bound {
    double measured_m = 0.0;
    double moved_since_m = 0.0;
    double lower_m() const { return measured_m - moved_since_m; }
  };

  /// Keeps the run's first contact: what touched, where (a robot's centre, or the middle
  /// between two robots' centres, world [m]) and when [s].
  void record_contact(const std::string& description, const Eigen::Vector2d& where_world_m, double time_s,
                      RunResult* result) const;

  CollisionWorld collision_;
  std::vector<std::string> names_;
  bool exhaustive_ = false;
  std::vector<Bound> walls_;
  std::vector<Bound> pairs_;  // a * n + b, a < b
  std::vector<double> last_clearance_m_;
  std::size_t exact_queries_ = 0;
  std::size_t skipped_queries_ = 0;
};

}  // namespace harness
