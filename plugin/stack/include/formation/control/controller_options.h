#pragma once

#include "formation/control/stall_relief.h"

namespace formation {

/// What a robot does when a teammate it is linked to goes stale.
enum class StaleTeammatePolicy {
  /// Brake to a stop at the acceleration limits until every linked teammate is fresh
  /// again (the default: a spring force from a position seen long ago is never applied).
  kBrake,
  /// Drop the links to stale teammates and go on with the fresh ones; brake when no
  /// fresh link is left. For teams that must keep moving when one robot is lost.
  kDropLinks,
};

/// Options of the per-robot control cycle.
struct ControllerOptions {
  /// Nominal control period [s], > 0. The first cycle integrates over it; later cycles
  /// integrate over the time since the previous cycle, clamped to (0, 3 periods].
  double control_period_s = 0.1;
  /// A teammate state older than this is stale [s], > 0.
  double teammate_timeout_s = 1.0;
  /// A follower whose newest scan is older than this brakes (no obstacle data); a leader's
  /// planner is given no scan, and asks to stop (scan_is_fresh) [s], > 0.
  double scan_timeout_s = 0.5;
  StaleTeammatePolicy stale_teammate_policy = StaleTeammatePolicy::kBrake;
  /// Bound on the total force F_i or F_L handed to the motion generator [N], > 0.
  double max_total_force_N = 40.0;

  /// Backing up, open point decided here: the paper's robots see ahead only (a 180-degree
  /// laser), and a force pointing behind a robot, a follower's springs or the leader's
  /// held by its followers, drove it backwards into walls it had never seen (the three
  /// corridors: the leader and the right follower at the narrowing's exit). When false
  /// (the default) the forward speed is held at or above 0, whatever
  /// MotionLimits::max_reverse_mps allows: a backward force slows and stops the robot, and
  /// its sideways part still turns it. True restores the paper's model.
  bool drive_backward = false;
  /// The braking-distance limit, a safety layer beyond the paper: a robot's forward speed
  /// v (the leader's too, from its own scan) is held so that driving on at v for one
  /// control period T and then braking at its linear acceleration limit a stops it before
  /// the nearest return its footprint would reach, less `stop_margin_m` (v T + v^2 / (2a)
  /// = room). That return is the nearest of up to four paths (free_distance_ahead_m):
  /// straight ahead, the arc of the motion generator's state (what the robot drives now),
  /// the arc of this cycle's command (what it turns to) and, when the limit slows that
  /// command, the arc of the slowed one (its turn rate stays, so its arc is tighter: a
  /// follower braking at a corridor's exit turned into the wall). Returns are the scan's,
  /// the remembered ones out of its view (`return_memory_s`) and, from the radio, points
  /// round every fresh teammate's footprint widened by `stop_margin_m` (a forward laser
  /// does not see a teammate beside the robot), or by `teammate_position_sigmas` of the
  /// two estimates' error when larger, and stretched along the teammate's heading over the
  /// way it goes before it can have stopped: on at its reported speed for the report's age
  /// and a control period, then braking at a (two followers closing head-on each braked
  /// for a still obstacle). The yaw rate is held likewise, turning on for a control period
  /// and `actuator_time_constant_s`, then braking at the angular acceleration limit, to
  /// what stops a turn in place 3 degrees before a corner meets one of those points
  /// (free_turn_angle_rad). And a robot faster than a T does not turn onto a new
  /// arc it could not stop on from v - a T, the least speed it can have next cycle, while
  /// the arc it is on is longer: it holds its curvature (with 200 ms radio and drifting
  /// estimates, followers at 0.6 m/s turned towards a teammate their laser showed 0.7 m
  /// away). The structure's forces alone let a follower pulled by its leader ram a
  /// teammate that had stopped in a narrow passage; with the straight strip alone, a robot
  /// turning towards a wall closed on it faster than it could brake; without T, a 300 ms
  /// cycle covered 0.12 m unbraked at 0.4 m/s; without the teammates, five robots in the
  /// narrow passage collided in 37 of 100 seeds, followers side by side turning into each
  /// other.
  bool braking_limit = true;
  /// The footprint, centred on the robot's origin [m], > 0 (a Pioneer 3-AT's).
  double footprint_length_m = 0.51;
  double footprint_width_m = 0.50;
  /// Free distance kept in front of the footprint when stopped [m], >= 0.
  double stop_margin_m = 0.15;
  /// The time constant the braking limit allows for in the robot's actuators [s], >= 0:
  /// the wheels follow a command as a first-order lag with it, so a robot told to slow
  /// goes on turning faster than told for about that long. The yaw rate's limit counts it
  /// as time the turn goes on before braking (control period plus this), the forward
  /// speed's does not: its stop margin (0.15 m) is above the way the lag adds at the
  /// fastest speed (0.7 m/s x 0.15 s = 0.105 m), whereas the turn's 3-degree margin is far
  /// below it (1.5 rad/s x 0.15 s = 13 degrees). (Without it, a follower of the five-robot
  /// three corridors, seed 1, relieved after 12 s, turned on the spot into a wall: the
  /// commanded turn stopped short of it, but the robot turned at 0.56 rad/s when told
  /// 0.17.) 0.15 s: the harness's simulated Pioneer (scenario robot.actuator_time_constant_s).
  double actuator_time_constant_s = 0.15;
  /// How many standard deviations of the error between this robot's position estimate and
  /// a teammate's widen that teammate's zone in the braking limit, >= 0: the zone's margin
  /// is the larger of `stop_margin_m` and k sqrt(s_own^2 + s_teammate^2), from the states'
  /// position_sigma_m (0 where a localiser reports none, as through Player's position2d).
  /// With estimates drifting 0.02 m/sqrt(s), robots turning in place swung a corner into a
  /// teammate outside their laser's view that the radio put 0.4 m farther off.
  double teammate_position_sigmas = 3.0;
  /// How long the braking limit remembers the laser's returns [s], >= 0 (0: not at all).
  /// Remembered returns within its 1.5 m reach that no valid reading of the current scan
  /// covers, beside and behind a forward laser's view, count as returns (RecentReturns;
  /// those on a teammate's zone are not remembered). Without them a follower turning on
  /// the spot at a funnel swung its rear corner into a wall it had seen a moment before
  /// (the narrow passage, 300 ms cycle).
  double return_memory_s = 3.0;

  /// Giving way, a second safety layer beyond the paper: a follower holds its forward speed
  /// to `give_way_speed_mps` while a follower listed before it in the formation is beside
  /// it, by the radio's states: less than give_way_ahead_m ahead of its centre, less than
  /// give_way_behind_m behind it, and less than give_way_side_m to either side, ahead and
  /// side taken along the leader's heading (its own when the leader is stale: followers
  /// turned towards each other in a funnel saw their neighbour "ahead" and neither gave
  /// way: the narrow passage, 100 seeds, 12 collisions measured along their own headings,
  /// 6 along the leader's, before the braking limit looked along the next arc). Two
  /// followers entering a narrowing side by side were pulled together by their links to
  /// the leader, neither seeing the other with its laser (180 degrees, ahead); with this,
  /// one falls in behind the other. give_way_side_m stays below the rest shape's spacing
  /// of followers side by side (1.8 m for the triangle), or the shape would never recover.
  bool give_way = true;
  double give_way_ahead_m = 0.8;   ///< > 0
  double give_way_behind_m = 0.6;  ///< >= 0
  double give_way_side_m = 1.5;    ///< > 0
  double give_way_speed_mps = 0.05;  ///< >= 0

  /// Stall relief, beyond the paper (StallRelief; both parts off when false).
  /// - A follower held in place (not moved stall_distance_m in stall_time_s, and not
  ///   giving way) is relieved until it is release_distance_m from where it stalled.
  ///   Meanwhile a wall it is past in the leader's direction pushes it only across the
  ///   leader's heading (EnvironmentForceOptions::past_walls_push_only_across), and its
  ///   turn in place stops where a corner's bearing reaches a return up to 1.5 cm beyond
  ///   the corners' circle (free_turn_angle_rad's beyond_corners_m), since with those
  ///   walls no longer pushing it back it comes closer to a corner. (At the narrow
  ///   passage's mouth, the funnel's walls, whose ends the follower is past, pushed it
  ///   back against its links' pull into the zone, and it turned on the spot there until
  ///   the leader's stuck rule stopped the team: 51 seeds of 1000. With those walls
  ///   pushing only across all the time, 985 passed, but the followers closed up at the
  ///   zone and two footprints were inside it together in the test suite's shortened
  ///   narrow passage, seed 1. Relieved after 20 s: 976, no collision; after 10 s: 986,
  ///   but 7 collisions without the wider turn check; after 12 s with it: 985.)
  /// - A follower held in place while giving way (stall.back_off) backs straight off, at
  ///   no more than stall.back_off_speed_mps, over its own track (OwnTrack: ground its
  ///   footprint covered, as the laser does not see behind), and short of what the braking
  ///   limit knows of behind it (remembered returns, teammates' zones) by stop_margin_m,
  ///   until it is stall.back_off_distance_m from where it stalled, gives way no more, or
  ///   has no room left. It first stops any turn, and its forces take over again after.
  ///   Needs braking_limit, which keeps the memory frame the track is in. (The stops left
  ///   after relief after 12 s were two followers wedged side by side at the mouth, each
  ///   nosed in towards the other, neither with room ahead or a free turn: 13 of 15. With
  ///   back-off and relief after 12 s, 990 of 1000; after 20 s, 974. Relief after 12 s
  ///   became the default once the turn's limit allowed for the actuators' lag
  ///   (actuator_time_constant_s): before, a follower of the five-robot three corridors,
  ///   seed 1, relieved after 12 s, turned on the spot into a wall.)
  bool stall_relief = true;
  StallReliefOptions stall;
};

}  // namespace formation
