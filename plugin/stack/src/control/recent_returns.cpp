#include "formation/control/recent_returns.h"

#include <algorithm>
#include <cmath>

#include "formation/common/angle.h"

namespace formation {
namespace {

// Side of the memory frame's grid cells that hold one remembered return each [m]. A wall's kept
// returns are then at most 2.8 cm apart, so the footprint meets one within 1.4 cm of where
// it meets the wall: at the corners' 0.36 m radius 2.2 degrees of turn, inside the turn
// check's 3-degree margin. And a robot standing still keeps a wall once, not once a scan.
constexpr double kCell_m = 0.02;
// The memory's clock runs while the robot's centre moves faster than this [m/s]: below any
// speed a robot drives at, above the odometry's creep.
constexpr double kMovingSpeed_mps = 0.02;

// Whether a valid reading of `scan` lies along the bearing of `p_robot_m` (robot frame).
// T_robot_sensor is the scan's.
bool covered_by(const LaserScan& scan, const RigidTransform2& T_robot_sensor, const Eigen::Vector2d& p_robot_m) {
  const double increment = scan.angle_increment_rad;
  if (!(std::abs(increment) > 0.0) || !std::isfinite(increment) || !std::isfinite(scan.start_angle_rad)) return false;
  const Eigen::Vector2d p_sensor = T_robot_sensor.inverse_transform_point(p_robot_m);
  const double bearing = std::atan2(p_sensor.y(), p_sensor.x());
  const double offset_rad = wrap_angle(bearing - scan.start_angle_rad);
  double beams = std::round(offset_rad / increment);
  // A scan whose first and last beams are more than half a turn apart (a 270-degree
  // laser) sees bearings more than pi past its first beam, which the wrap put before it.
  const double span_rad = std::abs(increment) * (static_cast<double>(scan.ranges_m.size()) - 1.0);
  if (beams < 0.0 && span_rad > M_PI) beams = std::round((offset_rad + std::copysign(2.0 * M_PI, increment)) / increment);
  if (!(beams >= 0.0) || beams >= static_cast<double>(scan.ranges_m.size())) return false;
  return scan.reading_kind(static_cast<std::size_t>(beams)) != ReadingKind::kInvalid;
}

}  // namespace

RecentReturns::RecentReturns(double memory_s, double radius_m) : memory_s_(memory_s), radius_m_(radius_m) {}

void RecentReturns::append_unseen(const LaserScan& scan, const Pose2& T_memory_robot,
                                  std::vector<Eigen::Vector2d>* points_robot_m) const {
  const RigidTransform2 memory_robot = T_memory_robot.rigid_transform();
  const RigidTransform2 robot_sensor = scan.T_robot_sensor.rigid_transform();
  for (const Entry& entry : entries_) {
    if (clock_s_ - entry.clock_s > memory_s_) continue;
    const Eigen::Vector2d p_robot = memory_robot.inverse_transform_point(entry.point_memory_m);
    if (p_robot.norm() > radius_m_ || covered_by(scan, robot_sensor, p_robot)) continue;
    points_robot_m->push_back(p_robot);
  }
}

void RecentReturns::clear() {
  entries_.clear();
  any_recorded_ = false;
  last_update_.reset();
}

void RecentReturns::record(const std::vector<Eigen::Vector2d>& returns_robot_m, const Pose2& T_memory_robot,
                           double scan_stamp_s, double now_s) {
  if (!(memory_s_ > 0.0)) return;
  // The clock advances by the time since the last call when the robot moved in it.
  if (last_update_) {
    const double elapsed_s = std::max(0.0, now_s - last_update_->first);
    if ((T_memory_robot.translation_m - last_update_->second).norm() > kMovingSpeed_mps * elapsed_s) clock_s_ += elapsed_s;
  }
  last_update_ = std::make_pair(now_s, Eigen::Vector2d(T_memory_robot.translation_m));
  incoming_.clear();
  if (!any_recorded_ || scan_stamp_s > last_stamp_s_) {
    any_recorded_ = true;
    last_stamp_s_ = scan_stamp_s;
    const RigidTransform2 memory_robot = T_memory_robot.rigid_transform();
    for (const Eigen::Vector2d& p_robot : returns_robot_m) {
      const Eigen::Vector2d p_memory = memory_robot.transform_point(p_robot);
      // Cells are indexed in 32 bits a side: 2 cm cells reach 40 000 km from the origin.
      const Eigen::Vector2d cell = (p_memory / kCell_m).array().floor();
      if (!(cell.cwiseAbs().maxCoeff() < 2e9)) continue;
      const std::uint64_t key = (std::uint64_t{static_cast<std::uint32_t>(static_cast<std::int32_t>(cell.x()))} << 32) |
                                static_cast<std::uint32_t>(static_cast<std::int32_t>(cell.y()));
      incoming_.push_back(Entry{key, p_memory, clock_s_});
    }
    // One per cell: of this scan's returns in a cell the last in beam order.
    std::stable_sort(incoming_.begin(), incoming_.end(), [](const Entry& a, const Entry& b) { return a.cell < b.cell; });
    const auto same_cell = [](const Entry& a, const Entry& b) { return a.cell == b.cell; };
    std::reverse(incoming_.begin(), incoming_.end());
    incoming_.erase(std::unique(incoming_.begin(), incoming_.end(), same_cell), incoming_.end());
    std::reverse(incoming_.begin(), incoming_.end());
  }
  // Merge with what is remembered, this scan's return winning a shared cell, and forget
  // what is too old or too far.
  const auto keep = [&](const Entry& entry) {
    return clock_s_ - entry.clock_s <= memory_s_ && (entry.point_memory_m - T_memory_robot.translation_m).norm() <= radius_m_;
  };
  merged_.clear();
  std::size_t i = 0, j = 0;
  while (i < entries_.size() || j < incoming_.size()) {
    const Entry* next;
    if (j == incoming_.size() || (i < entries_.size() && entries_[i].cell < incoming_[j].cell)) {
      next = &entries_[i++];
    } else {
      if (i < entries_.size() && entries_[i].cell == incoming_[j].cell) ++i;
      next = &incoming_[j++];
    }
    if (keep(*next)) merged_.push_back(*next);
  }
  entries_.swap(merged_);
}

}  // namespace formation
