// The simulated laser, the robot's drive, odometry and localisation, and the radio.
#include <cmath>

#include <gtest/gtest.h>

#include "formation/common/angle.h"
#include "free_map.h"
#include "harness/sim/diff_drive_robot.h"
#include "harness/sim/odometry.h"
#include "harness/sim/radio.h"
#include "harness/sim/seeded_random.h"
#include "harness/sim/simulated_laser.h"

namespace harness {
namespace {

// A 10 m x 10 m room of 0.05 m cells with walls on its border.
formation::OccupancyMap box_room() {
  formation::OccupancyMap map = formation::testing::free_map(200, 200, 0.05, {-5.0, -5.0});
  for (int k = 0; k < 200; ++k) {
    for (const formation::CellIndex c : {formation::CellIndex{k, 0}, formation::CellIndex{k, 199},
                                         formation::CellIndex{0, k}, formation::CellIndex{199, k}}) {
      map.cells[map.geometry.linear(c)] = formation::CellOccupancy::kOccupied;
    }
  }
  return map;
}

LaserModel noiseless() {
  LaserModel model;
  model.range_noise_sigma_m = 0.0;
  model.T_robot_sensor = formation::Pose2{};
  return model;
}

TEST(SimulatedLaser, SeesWallsRobotsAndPeopleAtTheirTrueRanges) {
  const GridWorld world(box_room());
  SimulatedLaser laser(noiseless(), component_generator(1, 1));
  const std::vector<OrientedBox> robots{{formation::Pose2{{2.0, 0.0}, 0.0}, 0.5, 0.5}};
  const std::vector<Eigen::Vector2d> people{{0.0, 3.0}};
  const formation::LaserScan scan = laser.scan(formation::Pose2{}, 1.5, world, robots, kNoOwnBody, people, 0.25);
  ASSERT_EQ(scan.ranges_m.size(), 181u);
  EXPECT_EQ(scan.stamp_s, 1.5);
  EXPECT_NEAR(scan.ranges_m[90], 1.75, 1e-9);   // ahead: the robot's near face
  EXPECT_NEAR(scan.ranges_m[180], 2.75, 1e-9);  // left: the person
  EXPECT_NEAR(scan.ranges_m[0], 4.95, 1e-9);    // right: the wall's inner face at y = -4.95
  EXPECT_NEAR(scan.ranges_m[45], 4.95 / std::cos(M_PI / 4.0), 1e-9);
}

TEST(SimulatedLaser, NoEchoReadsMaxRange) {
  const GridWorld world(box_room());
  LaserModel model = noiseless();
  model.max_range_m = 3.0;
  SimulatedLaser laser(model, component_generator(1, 1));
  const formation::LaserScan scan = laser.scan(formation::Pose2{}, 0.0, world, {}, kNoOwnBody, {}, 0.25);
  for (const double r : scan.ranges_m) EXPECT_EQ(r, 3.0);
}

TEST(SimulatedLaser, NoiseHasItsDeviationAndFollowsTheSeed) {
  const GridWorld world(box_room());
  LaserModel model = noiseless();
  model.range_noise_sigma_m = 0.02;
  SimulatedLaser laser(model, component_generator(7, 1));
  double sum = 0.0, sum_sq = 0.0;
  int n = 0;
  for (int k = 0; k < 200; ++k) {
    const formation::LaserScan scan = laser.scan(formation::Pose2{}, 0.0, world, {}, kNoOwnBody, {}, 0.25);
    const double error = scan.ranges_m[90] - 4.95;
    sum += error;
    sum_sq += error * error;
    ++n;
  }
  const double mean = sum / n, sigma = std::sqrt(sum_sq / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4.0 * 0.02 / std::sqrt(n));
  EXPECT_NEAR(sigma, 0.02, 0.004);
  SimulatedLaser a(model, component_generator(7, 1)), b(model, component_generator(7, 1)), c(model, component_generator(8, 1));
  const auto sa = a.scan(formation::Pose2{}, 0.0, world, {}, kNoOwnBody, {}, 0.25);
  EXPECT_EQ(sa.ranges_m, b.scan(formation::Pose2{}, 0.0, world, {}, kNoOwnBody, {}, 0.25).ranges_m);
  EXPECT_NE(sa.ranges_m, c.scan(formation::Pose2{}, 0.0, world, {}, kNoOwnBody, {}, 0.25).ranges_m);
}

// Every beam tested against every body and person, as the culled scan must read.
std::vector<double> brute_force_ranges(const LaserModel& model, const formation::Pose2& T_world_robot,
                                       const GridWorld& world, const std::vector<OrientedBox>& bodies,
                                       std::size_t own_body, const std::vector<Eigen::Vector2d>& people,
                                       double radius_m) {
  const formation::Pose2 T_world_sensor = T_world_robot.compose(model.T_robot_sensor);
  std::vector<double> ranges;
  for (std::size_t k = 0; k < model.beam_count(); ++k) {
    const double angle = T_world_sensor.heading_rad - 0.5 * model.field_of_view_rad + k * model.angle_increment_rad;
    const Eigen::Vector2d origin = T_world_sensor.translation_m, direction(std::cos(angle), std::sin(angle));
    double range = world.ray_distance_m(origin, direction, model.max_range_m);
    for (std::size_t j = 0; j < bodies.size(); ++j) {
      if (j != own_body) range = std::min(range, bodies[j].ray_distance_m(origin, direction));
    }
    for (const Eigen::Vector2d& centre : people) {
      range = std::min(range, ray_circle_distance_m(origin, direction, centre, radius_m));
    }
    ranges.push_back(range < model.max_range_m ? range : model.max_range_m);
  }
  return ranges;
}

TEST(SimulatedLaser, CulledScanReadsWhatTestingEveryBeamReads) {
  const GridWorld world(box_room());
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> coordinate(-4.0, 4.0), heading(-M_PI, M_PI);
  for (const double field_of_view : {M_PI, 2.0 * M_PI - M_PI / 180.0}) {
    LaserModel model = noiseless();
    model.field_of_view_rad = field_of_view;
    model.max_range_m = 5.0;
    model.T_robot_sensor = formation::Pose2{{0.16, 0.0}, 0.0};
    for (int scene = 0; scene < 200; ++scene) {
      std::vector<OrientedBox> bodies;
      for (int j = 0; j < 12; ++j) bodies.push_back({formation::Pose2{{coordinate(random), coordinate(random)}, heading(random)}, 0.51, 0.5});
      std::vector<Eigen::Vector2d> people;
      for (int j = 0; j < 4; ++j) people.emplace_back(coordinate(random), coordinate(random));
      SimulatedLaser laser(model, component_generator(1, 1));
      const formation::LaserScan scan = laser.scan(bodies[0].T_world_box, 0.0, world, bodies, 0, people, 0.25);
      const std::vector<double> expected = brute_force_ranges(model, bodies[0].T_world_box, world, bodies, 0, people, 0.25);
      ASSERT_EQ(scan.ranges_m.size(), expected.size());
      for (std::size_t k = 0; k < expected.size(); ++k) {
        ASSERT_NEAR(scan.ranges_m[k], expected[k], 1e-9) << "scene " << scene << ", beam " << k;
      }
    }
  }
}

formation::RobotModel unlimited_drive() {
  formation::RobotModel model;
  model.limits.max_linear_accel_mps2 = model.limits.max_angular_accel_radps2 = 1e6;
  model.limits.deadband_linear_mps = model.limits.deadband_angular_radps = 0.0;
  return model;
}

TEST(DiffDriveRobot, SpeedFollowsTheCommandWithItsLag) {
  formation::RobotModel model = unlimited_drive();
  DiffDriveRobot robot(formation::Pose2{}, model);
  robot.command({0.5, 0.0});
  for (int k = 0; k < 30; ++k) robot.step(0.01);
  EXPECT_NEAR(robot.velocity().linear_mps, 0.5 * (1.0 - std::exp(-0.3 / model.actuator_time_constant_s)), 1e-12);
  EXPECT_EQ(robot.pose().translation_m.y(), 0.0);
  EXPECT_GT(robot.pose().translation_m.x(), 0.0);
}

TEST(DiffDriveRobot, AccelerationAndSpeedLimitsAndDeadBandHold) {
  formation::RobotModel model;  // a Pioneer's limits
  DiffDriveRobot robot(formation::Pose2{}, model);
  robot.command({5.0, 5.0});
  double previous = 0.0;
  for (int k = 0; k < 400; ++k) {
    robot.step(0.01);
    EXPECT_LE(robot.velocity().linear_mps - previous, model.limits.max_linear_accel_mps2 * 0.01 + 1e-12);
    previous = robot.velocity().linear_mps;
  }
  EXPECT_DOUBLE_EQ(robot.velocity().linear_mps, model.limits.max_forward_mps);
  EXPECT_DOUBLE_EQ(robot.velocity().angular_radps, model.limits.max_angular_radps);
  DiffDriveRobot still(formation::Pose2{{1.0, 2.0}, 0.3}, model);
  still.command({0.5 * model.limits.deadband_linear_mps, 0.5 * model.limits.deadband_angular_radps});
  for (int k = 0; k < 100; ++k) still.step(0.01);
  EXPECT_EQ(still.pose().translation_m, Eigen::Vector2d(1.0, 2.0));
  EXPECT_EQ(still.pose().heading_rad, 0.3);
}

TEST(Localisation, NoiseHasItsDeviations) {
  DiffDriveRobot robot(formation::Pose2{{1.0, -1.0}, 0.5}, formation::RobotModel{});
  LocalisationModel model;
  std::mt19937_64 generator = component_generator(3, 2);
  double sum_sq_x = 0.0, sum_sq_theta = 0.0;
  const int n = 2000;
  for (int k = 0; k < n; ++k) {
    const formation::RobotState s = localise(robot, 0.1 * k, model, &generator);
    sum_sq_x += std::pow(s.T_world_robot.translation_m.x() - 1.0, 2);
    sum_sq_theta += std::pow(s.T_world_robot.heading_rad - 0.5, 2);
    EXPECT_EQ(s.stamp_s, 0.1 * k);
    EXPECT_EQ(s.position_sigma_m, model.position_sigma_m);  // the localiser reports its noise
  }
  EXPECT_NEAR(std::sqrt(sum_sq_x / n), model.position_sigma_m, 0.1 * model.position_sigma_m);
  EXPECT_NEAR(std::sqrt(sum_sq_theta / n), model.heading_sigma_rad, 0.1 * model.heading_sigma_rad);
}

// Without calibration errors, odometry is the true motion since the start, in the frame
// of the start pose: the robot's start pose inverse, composed with its true pose.
TEST(Odometry, WithoutErrorsItIsTheTrueMotionFromTheStart) {
  const formation::Pose2 T_world_start{{1.0, -2.0}, 0.7};
  DiffDriveRobot robot(T_world_start, unlimited_drive());
  OdometryModel model;
  model.linear_scale_sigma = model.angular_scale_sigma = 0.0;
  std::mt19937_64 generator = component_generator(1, 6);
  Odometry odometry(model, &generator);
  const formation::VelocityCommand commands[] = {{0.5, 0.0}, {0.3, 0.8}, {0.0, -1.2}, {-0.2, 0.4}};
  for (const formation::VelocityCommand& command : commands) {
    robot.command(command);
    for (int k = 0; k < 100; ++k) {
      robot.step(0.01);
      odometry.integrate(robot.velocity(), 0.01);
    }
  }
  const Eigen::Vector2d expected = T_world_start.inverse_transform_point(robot.pose().translation_m);
  EXPECT_NEAR((odometry.T_odom_robot().translation_m - expected).norm(), 0.0, 1e-9);
  EXPECT_NEAR(formation::wrap_angle(odometry.T_odom_robot().heading_rad - (robot.pose().heading_rad - 0.7)), 0.0, 1e-9);
}

// Each robot's odometry scales its travel and its turn by factors of its own: driven 1 m
// straight and turned a quarter in place, 2000 robots' odometry reads 1 m and 90 degrees
// scaled by factors whose spread is the model's deviations.
TEST(Odometry, ScalesTravelAndTurnByCalibrationErrorsOfTheirDeviations) {
  const OdometryModel model;  // 1 % of the travel, 2 % of the turn
  const int n = 2000;
  double sum_sq_travel = 0.0, sum_sq_turn = 0.0;
  for (int k = 0; k < n; ++k) {
    std::mt19937_64 generator = component_generator(static_cast<std::uint64_t>(k), 6);
    Odometry straight(model, &generator);
    for (int step = 0; step < 100; ++step) straight.integrate({1.0, 0.0}, 0.01);
    EXPECT_NEAR(straight.T_odom_robot().translation_m.y(), 0.0, 1e-12);
    const double travel_scale = straight.T_odom_robot().translation_m.x();
    generator = component_generator(static_cast<std::uint64_t>(k), 6);
    Odometry turning(model, &generator);  // the same robot: the same factors
    for (int step = 0; step < 100; ++step) turning.integrate({0.0, M_PI / 2.0}, 0.01);
    EXPECT_NEAR(turning.T_odom_robot().translation_m.norm(), 0.0, 1e-12);
    const double turn_scale = turning.T_odom_robot().heading_rad / (M_PI / 2.0);
    sum_sq_travel += std::pow(travel_scale - 1.0, 2);
    sum_sq_turn += std::pow(turn_scale - 1.0, 2);
  }
  EXPECT_NEAR(std::sqrt(sum_sq_travel / n), model.linear_scale_sigma, 0.1 * model.linear_scale_sigma);
  EXPECT_NEAR(std::sqrt(sum_sq_turn / n), model.angular_scale_sigma, 0.1 * model.angular_scale_sigma);
}

formation::RobotState state_at(double stamp_s) {
  formation::RobotState s;
  s.stamp_s = stamp_s;
  s.T_world_robot.translation_m = {stamp_s, 0.0};
  return s;
}

TEST(Radio, DeliversAfterItsLatencyToEveryOtherRobot) {
  Radio radio(3, RadioModel{0.05, 0.0}, component_generator(1, 3));
  radio.broadcast(0, state_at(1.0), 1.0);
  radio.deliver(1.04);
  EXPECT_FALSE(radio.received_by(1)[0]);
  radio.deliver(1.05);
  ASSERT_TRUE(radio.received_by(1)[0]);
  ASSERT_TRUE(radio.received_by(2)[0]);
  EXPECT_EQ(radio.received_by(1)[0]->stamp_s, 1.0);
  EXPECT_FALSE(radio.received_by(0)[0]);  // not to itself
  // The newest state by stamp is kept.
  radio.broadcast(0, state_at(2.0), 2.0);
  radio.deliver(3.0);
  EXPECT_EQ(radio.received_by(2)[0]->stamp_s, 2.0);
}

TEST(Radio, LosesMessagesAtItsRateAndFollowsTheSeed) {
  Radio radio(2, RadioModel{0.0, 0.3}, component_generator(5, 3));
  for (int k = 0; k < 10000; ++k) radio.broadcast(0, state_at(k), k);
  EXPECT_EQ(radio.sent(), 10000u);
  // Binomial: 3000 expected, standard deviation about 46.
  EXPECT_NEAR(static_cast<double>(radio.lost()), 3000.0, 5.0 * 46.0);
  Radio again(2, RadioModel{0.0, 0.3}, component_generator(5, 3));
  for (int k = 0; k < 10000; ++k) again.broadcast(0, state_at(k), k);
  EXPECT_EQ(again.lost(), radio.lost());
}

}  // namespace
}  // namespace harness
