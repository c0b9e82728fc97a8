#include "formation/control/own_track.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "formation/common/angle.h"

namespace formation {
namespace {

// The rear edge's samples are at most this far apart [m].
constexpr double kEdgeSpacing_m = 0.05;
// A point this close outside a recorded footprint still counts as on it [m]: rounding.
constexpr double kOnTrackTolerance_m = 1e-9;

}  // namespace

OwnTrack::OwnTrack(std::size_t capacity, double spacing_m, double spacing_rad)
    : capacity_(capacity), spacing_m_(spacing_m), spacing_rad_(spacing_rad) {}

void OwnTrack::record(const Pose2& T_memory_robot) {
  if (!poses_.empty()) {
    const Pose2& last = poses_.back();
    if ((T_memory_robot.translation_m - last.translation_m).norm() < spacing_m_ &&
        std::abs(wrap_angle(T_memory_robot.heading_rad - last.heading_rad)) < spacing_rad_) {
      return;
    }
  }
  poses_.push_back(T_memory_robot);
  if (poses_.size() > capacity_) poses_.pop_front();
}

void OwnTrack::clear() { poses_.clear(); }

bool OwnTrack::on_track(const Eigen::Vector2d& point_memory_m, const Footprint& footprint) const {
  const double hl = 0.5 * footprint.length_m + kOnTrackTolerance_m;
  const double hw = 0.5 * footprint.width_m + kOnTrackTolerance_m;
  return std::any_of(poses_.begin(), poses_.end(), [&](const Pose2& T_memory_pose) {
    const Eigen::Vector2d q = T_memory_pose.inverse_transform_point(point_memory_m);
    return std::abs(q.x()) <= hl && std::abs(q.y()) <= hw;
  });
}

double OwnTrack::free_distance_back_m(const Pose2& T_memory_robot, const Footprint& footprint, double horizon_m,
                                      double step_m, double curvature_per_m) const {
  // Straight back, the rear edge moved back; along an arc, the whole outline on the arc.
  std::vector<Eigen::Vector2d> outline_robot_m;
  if (curvature_per_m == 0.0) {
    const double hl = 0.5 * footprint.length_m, hw = 0.5 * footprint.width_m;
    const int samples = std::max(1, static_cast<int>(std::ceil(footprint.width_m / kEdgeSpacing_m)));
    for (int i = 0; i <= samples; ++i) {
      outline_robot_m.emplace_back(-hl, -hw + footprint.width_m * (static_cast<double>(i) / samples));
    }
  } else {
    append_footprint_outline(Pose2{}, footprint, kEdgeSpacing_m, &outline_robot_m);
  }
  const int steps = static_cast<int>(std::floor(horizon_m / step_m + 1e-9));
  double free_m = 0.0;
  for (int s = 1; s <= steps; ++s) {
    const double back_m = s * step_m;
    const RigidTransform2 robot_step = pose_along_arc(curvature_per_m, -back_m).rigid_transform();
    for (const Eigen::Vector2d& q_robot_m : outline_robot_m) {
      if (!on_track(T_memory_robot.transform_point(robot_step.transform_point(q_robot_m)), footprint)) return free_m;
    }
    free_m = back_m;
  }
  return free_m;
}

std::optional<Eigen::Vector2d> OwnTrack::way_back_robot_m(const Pose2& T_memory_robot, double distance_m) const {
  for (auto it = poses_.rbegin(); it != poses_.rend(); ++it) {
    if ((it->translation_m - T_memory_robot.translation_m).norm() >= distance_m) {
      return T_memory_robot.inverse_transform_point(it->translation_m);
    }
  }
  return std::nullopt;
}

}  // namespace formation
