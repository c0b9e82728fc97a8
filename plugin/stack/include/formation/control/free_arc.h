#pragma once

#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "formation/common/pose2.h"
#include "formation/robot/footprint.h"

namespace formation {

/// The pose reached after `arc_length_m` [m] (< 0: driven backwards) along the arc of
/// `curvature_per_m` [1/m] (> 0 turns left going forward) from the robot frame's origin,
/// in that frame.
Pose2 pose_along_arc(double curvature_per_m, double arc_length_m);

/// How far the robot's centre can drive forward along the arc of constant curvature
/// `curvature_per_m` (1/m, positive turning left; 0: straight ahead) before its footprint
/// first covers one of `points_robot_m` (robot frame at the start of the arc, m) [m].
///
/// Every point counts, beside and behind the centre too: on a tight arc the corner outside
/// the turn swings out sideways and back, into remembered returns and teammates' zones a
/// forward laser does not see (only a point already under the footprint behind its centre,
/// which the body drives off, is left out). The arc is followed in steps of at most `step_m` (> 0) up to
/// `horizon_m` (>= 0); the answer is the last step before contact (0 when a point is
/// already under the footprint), so it errs short by less than one step, and it is
/// +infinity when no point is reached within the horizon. Straight ahead the answer is
/// exact: the distance from the footprint's front edge to the nearest point in the strip
/// it sweeps.
double free_arc_length_m(const std::vector<Eigen::Vector2d>& points_robot_m, double curvature_per_m,
                         const Footprint& footprint, double horizon_m, double step_m);

/// How far the robot can turn in place in the direction of `direction` (> 0: to the left,
/// counter-clockwise; < 0: to the right) before its footprint first covers one of
/// `points_robot_m` (robot frame, m) [rad]. Every point counts, beside and behind the
/// centre too: a corner swings round. Turned in steps of at most `step_rad` (> 0) up to
/// `horizon_rad` (>= 0); the answer is the last step before contact (0 when a point is
/// under the footprint already), +infinity when no point is reached within the horizon.
///
/// A point beyond the circle the corners sweep, by no more than `beyond_corners_m` (>= 0,
/// m), counts as reached when a corner's bearing from the centre, turning, reaches the
/// point's: the corner passes within that margin of it. A wall whose nearest point lies a
/// few millimetres inside the circle is seen by a laser with centimetres of noise as often
/// just outside it as inside (0: only points within the circle count).
double free_turn_angle_rad(const std::vector<Eigen::Vector2d>& points_robot_m, double direction,
                           const Footprint& footprint, double horizon_rad, double step_rad,
                           double beyond_corners_m);

}  // namespace formation
