// The Player adapter itself (plugin/driver/player/formation_driver.cc), run against the
// Player double (tests/player_standin): what it refuses at set-up, the devices it asks for,
// the laser geometry it requests, CMD_VEL passed through while idle, goals by CMD_POS and by
// the planner interface, waypoint replies, requests forwarded, a stale laser braking the
// robot, and the stop and unsubscriptions on shutdown.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "player_double.h"

extern "C" int player_driver_init(DriverTable* table);

namespace {

namespace pd = player_double;

const std::string kSource = FORMATION_SOURCE_DIR;
const player_devaddr_t kProvided = pd::address("position2d:10");
const player_devaddr_t kUsedLaser = pd::address("laser:10");
const player_devaddr_t kPlanner = pd::address("planner:0");
const player_devaddr_t kInput = pd::address("position2d:0");
const player_devaddr_t kOutput = pd::address("position2d:1");
const player_devaddr_t kLaser = pd::address("laser:0");
const player_devaddr_t kLeft = pd::address("position2d:11");
const player_devaddr_t kRight = pd::address("position2d:12");
const player_devaddr_t kLeader = pd::address("position2d:13");

// A driver block: `robot` of the triangle, with the devices a robot of it needs.
void write_block(const std::string& robot, bool planner) {
  pd::reset();
  pd::set_option("config", {kSource + "/plugin/config/triangle.yaml"});
  pd::set_option("robot", {robot});
  std::vector<std::string> provides{"position2d:10", "laser:10"};
  if (planner) provides.push_back("planner:0");
  pd::set_option("provides", provides);
  std::vector<std::string> needs{"input:::position2d:0", "output:::position2d:1", "laser:0"};
  if (robot != "left") needs.push_back("left:::position2d:11");
  if (robot != "right") needs.push_back("right:::position2d:12");
  if (robot != "leader") needs.push_back("leader:::position2d:13");
  pd::set_option("requires", needs);
  if (robot == "leader") pd::set_option("map", {kSource + "/maps/demo/narrowing_corridor.yaml"});
}

// The devices, the laser answering its geometry request (mounted 0.16 m ahead) from the
// request after its first `unanswered` ones, and the output device answering any other
// request with four bytes.
void add_devices(int unanswered = 0) {
  pd::add_device(kInput);
  pd::add_device(kOutput, [](uint8_t, const void*) { return std::optional<std::vector<unsigned char>>({1, 2, 3, 4}); });
  auto asked = std::make_shared<int>(0);
  using Reply = std::optional<std::vector<unsigned char>>;
  pd::add_device(kLaser, [asked, unanswered](uint8_t subtype, const void*) -> Reply {
    if (subtype != PLAYER_LASER_REQ_GET_GEOM || ++*asked <= unanswered) return std::nullopt;
    player_laser_geom_t geom{};
    geom.pose.px = 0.16;
    const auto* bytes = reinterpret_cast<const unsigned char*>(&geom);
    return std::vector<unsigned char>(bytes, bytes + sizeof geom);
  });
  for (const player_devaddr_t& mate : {kLeft, kRight, kLeader}) pd::add_device(mate);
}

Driver* make_driver() {
  DriverTable table;
  player_driver_init(&table);
  const DriverInitFn init = pd::registered("formation");
  if (!init) return nullptr;
  return init(pd::cfg(), 1);
}

// A scan of the 4 m corridor around the robot at the origin: 181 beams, walls at y = +-2 m.
std::vector<float> corridor_scan() {
  std::vector<float> ranges;
  for (int k = 0; k <= 180; ++k) {
    const double angle = (-90.0 + k) * M_PI / 180.0;
    const double s = std::abs(std::sin(angle));
    ranges.push_back(static_cast<float>(s < 2.0 / 7.9 ? 7.9 : 2.0 / s));
  }
  return ranges;
}

std::size_t count(const std::vector<pd::Recorded>& records, const player_devaddr_t& addr, uint8_t type, uint8_t subtype) {
  std::size_t n = 0;
  for (const pd::Recorded& r : records) n += Device::MatchDeviceAddress(r.addr, addr) && r.type == type && r.subtype == subtype;
  return n;
}

// One control cycle of the driver's thread at `now_s`: the robot's state, its odometry,
// the teammates' states and (unless `scan` is off) a scan, all stamped now; then the clock
// moves and the test waits for the cycle's publications.
class Cycles {
 public:
  explicit Cycles(bool leader) : leader_(leader) {}
  bool run(double now_s, bool scan = true) {
    const std::size_t before = count(pd::published(), kProvided, PLAYER_MSGTYPE_DATA, PLAYER_POSITION2D_DATA_STATE);
    const std::size_t scans_before = count(pd::published(), kUsedLaser, PLAYER_MSGTYPE_DATA, PLAYER_LASER_DATA_SCAN);
    const std::size_t planner_before = count(pd::published(), kPlanner, PLAYER_MSGTYPE_DATA, PLAYER_PLANNER_DATA_STATE);
    const player_pose2d_t still{0.0, 0.0, 0.0};
    pd::deliver_state(kInput, {0.0, 0.0, 0.0}, still, now_s);
    pd::deliver_state(kOutput, {0.0, 0.0, 0.0}, still, now_s);
    pd::deliver_state(kLeft, {-1.2, 0.9, 0.0}, still, now_s);
    pd::deliver_state(kRight, {-1.2, -0.9, 0.0}, still, now_s);
    if (!leader_) pd::deliver_state(kLeader, {0.0, 0.0, 0.0}, still, now_s);
    if (scan) pd::deliver_scan(kLaser, corridor_scan(), -M_PI / 2.0, M_PI / 180.0, 8.0, now_s);
    if (!pd::wait_for(pd::queue_empty)) return false;
    pd::set_time(now_s);
    // A cycle has run when it published the planner's state (leader) or, for an active
    // follower, the scan as used; the robot's own state was republished in any case.
    return pd::wait_for([&] {
      const bool state = count(pd::published(), kProvided, PLAYER_MSGTYPE_DATA, PLAYER_POSITION2D_DATA_STATE) > before;
      const bool cycled = leader_ ? count(pd::published(), kPlanner, PLAYER_MSGTYPE_DATA, PLAYER_PLANNER_DATA_STATE) > planner_before
                                  : count(pd::published(), kUsedLaser, PLAYER_MSGTYPE_DATA, PLAYER_LASER_DATA_SCAN) > scans_before || !scan;
      return state && cycled;
    });
  }

 private:
  bool leader_;
};

// A driver for `robot` with all its devices, its thread started and MainSetup done.
Driver* start_driver(const std::string& robot, bool planner, int unanswered_geometry_requests = 0) {
  write_block(robot, planner);
  add_devices(unanswered_geometry_requests);
  Driver* driver = make_driver();
  if (!driver || driver->Setup() != 0 || !pd::wait_for([] { return pd::main_setup_result().has_value(); })) return nullptr;
  return driver;
}

// The planner's state the driver published last.
player_planner_data_t last_planner_state() {
  pd::Recorded state;
  for (const pd::Recorded& r : pd::published()) {
    if (Device::MatchDeviceAddress(r.addr, kPlanner) && r.type == PLAYER_MSGTYPE_DATA) state = r;
  }
  return state.as<player_planner_data_t>();
}

std::vector<pd::Recorded> velocity_commands() {
  std::vector<pd::Recorded> out;
  for (const pd::Recorded& r : pd::sent_to(kOutput)) {
    if (r.type == PLAYER_MSGTYPE_CMD && r.subtype == PLAYER_POSITION2D_CMD_VEL) out.push_back(r);
  }
  return out;
}

TEST(DriverAdapter, RegistersAsFormationAndProvidesItsInterfaces) {
  write_block("leader", true);
  Driver* driver = make_driver();
  ASSERT_NE(driver, nullptr);
  EXPECT_EQ(pd::error_code(), 0);
  const std::vector<player_devaddr_t> interfaces = pd::interfaces();
  ASSERT_EQ(interfaces.size(), 3u);
  EXPECT_TRUE(Device::MatchDeviceAddress(interfaces[0], kProvided));
  EXPECT_TRUE(Device::MatchDeviceAddress(interfaces[1], kUsedLaser));
  EXPECT_TRUE(Device::MatchDeviceAddress(interfaces[2], kPlanner));
  delete driver;
}

TEST(DriverAdapter, BadBlocksAreRefusedAtConstruction) {
  // No laser among the required devices.
  write_block("left", false);
  pd::set_option("requires", {"input:::position2d:0", "output:::position2d:1", "right:::position2d:12",
                              "leader:::position2d:13"});
  delete make_driver();
  EXPECT_EQ(pd::error_code(), -1);
  // A teammate's position2d missing.
  write_block("left", false);
  pd::set_option("requires", {"input:::position2d:0", "output:::position2d:1", "laser:0", "leader:::position2d:13"});
  delete make_driver();
  EXPECT_EQ(pd::error_code(), -1);
  // A planner interface on a follower.
  write_block("left", true);
  delete make_driver();
  EXPECT_EQ(pd::error_code(), -1);
  // No position2d to provide.
  write_block("left", false);
  pd::set_option("provides", {"laser:10"});
  delete make_driver();
  EXPECT_EQ(pd::error_code(), -1);
  // A bad option: the seam's refusal.
  write_block("left", false);
  pd::set_option("gains", {"30", "-1", "20", "2"});
  delete make_driver();
  EXPECT_EQ(pd::error_code(), -1);
}

TEST(DriverAdapter, SetupFailsWhenARequiredDeviceCannotBeFound) {
  write_block("left", false);
  add_devices();
  pd::set_option("requires", {"input:::position2d:0", "output:::position2d:1", "laser:7", "right:::position2d:12",
                              "leader:::position2d:13"});  // laser:7 exists nowhere
  Driver* driver = make_driver();
  ASSERT_EQ(pd::error_code(), 0);
  ASSERT_EQ(driver->Setup(), 0);
  ASSERT_TRUE(pd::wait_for([] { return pd::main_setup_result().has_value(); }));
  EXPECT_EQ(*pd::main_setup_result(), -1);
  driver->Shutdown();
  delete driver;
}

// A laser whose driver does not have its geometry yet (Stage's ranger behind rangertolaser,
// the server starting on a busy computer) is asked again until it answers.
TEST(DriverAdapter, AsksTheLaserItsGeometryAgainUntilItAnswers) {
  Driver* driver = start_driver("left", false, 2);
  ASSERT_NE(driver, nullptr);
  EXPECT_EQ(*pd::main_setup_result(), 0);
  EXPECT_EQ(pd::asked_of(kLaser).size(), 3u);
  driver->Shutdown();
  delete driver;
}

TEST(DriverAdapter, SubscribesAsksTheLaserItsGeometryAndPassesCommandsThroughWhileIdle) {
  Driver* driver = start_driver("left", false);
  ASSERT_NE(driver, nullptr);
  ASSERT_EQ(*pd::main_setup_result(), 0);
  for (const player_devaddr_t& d : {kInput, kOutput, kLaser, kRight, kLeader}) EXPECT_EQ(pd::subscribers(d), 1);
  const std::vector<pd::Recorded> asked = pd::asked_of(kLaser);
  ASSERT_EQ(asked.size(), 1u);
  EXPECT_EQ(asked[0].type, PLAYER_MSGTYPE_REQ);
  EXPECT_EQ(asked[0].subtype, PLAYER_LASER_REQ_GET_GEOM);

  // Idle (no teammate heard): a CMD_VEL to our position2d goes to the output as it came.
  player_position2d_cmd_vel_t cmd{};
  cmd.vel.px = 0.25;
  cmd.vel.pa = -0.1;
  cmd.state = 1;
  pd::deliver(kProvided, PLAYER_MSGTYPE_CMD, PLAYER_POSITION2D_CMD_VEL, &cmd, sizeof cmd);
  ASSERT_TRUE(pd::wait_for([] { return velocity_commands().size() == 1; }));
  const auto passed = velocity_commands()[0].as<player_position2d_cmd_vel_t>();
  EXPECT_EQ(passed.vel.px, 0.25);
  EXPECT_EQ(passed.vel.pa, -0.1);

  // A request to our position2d is forwarded to the output; its reply comes back under
  // our address.
  pd::deliver(kProvided, PLAYER_MSGTYPE_REQ, 1, nullptr, 0);
  ASSERT_TRUE(pd::wait_for([] { return count(pd::published(), kProvided, PLAYER_MSGTYPE_RESP_ACK, 1) == 1; }));
  EXPECT_EQ(pd::asked_of(kOutput).size(), 1u);
  driver->Shutdown();
  delete driver;
}

TEST(DriverAdapter, ALeaderDrivesToACommandedGoalRepliesWithItsWaypointsAndBrakesOnAStaleLaser) {
  Driver* driver = start_driver("leader", true);
  ASSERT_NE(driver, nullptr);
  ASSERT_EQ(*pd::main_setup_result(), 0);
  Cycles cycles(true);
  ASSERT_TRUE(cycles.run(0.1));
  EXPECT_TRUE(velocity_commands().empty());  // idle: no goal

  // The goal by CMD_POS: the leader drives, and the planner's state names the goal.
  player_position2d_cmd_pos_t goal{};
  goal.pos.px = 12.0;
  pd::deliver(kProvided, PLAYER_MSGTYPE_CMD, PLAYER_POSITION2D_CMD_POS, &goal, sizeof goal);
  double now_s = 0.1;
  for (int k = 0; k < 15; ++k) ASSERT_TRUE(cycles.run(now_s += 0.1));
  std::vector<pd::Recorded> commands = velocity_commands();
  ASSERT_FALSE(commands.empty());
  EXPECT_GT(commands.back().as<player_position2d_cmd_vel_t>().vel.px, 0.05);
  const player_planner_data_t planner = last_planner_state();
  EXPECT_EQ(planner.goal.px, 12.0);
  EXPECT_EQ(planner.valid, 1);
  EXPECT_GT(planner.waypoints_count, 2u);

  // The waypoints on request: from the leader to the goal.
  pd::deliver(kPlanner, PLAYER_MSGTYPE_REQ, PLAYER_PLANNER_REQ_GET_WAYPOINTS, nullptr, 0);
  ASSERT_TRUE(pd::wait_for(
      [] { return count(pd::published(), kPlanner, PLAYER_MSGTYPE_RESP_ACK, PLAYER_PLANNER_REQ_GET_WAYPOINTS) == 1; }));
  for (const pd::Recorded& r : pd::published()) {
    if (r.type != PLAYER_MSGTYPE_RESP_ACK || !Device::MatchDeviceAddress(r.addr, kPlanner)) continue;
    ASSERT_GT(r.waypoints.size(), 2u);
    EXPECT_NEAR(r.waypoints.back().px, 12.0, 0.2);
    EXPECT_GT(r.as<player_planner_waypoints_req_t>().waypoints_distance, 11.0);
  }

  // The laser falls silent: the driver cycles on its clock (every 1.5 periods, so each
  // 0.2 s step makes one), and past the scan timeout (0.5 s) the leader brakes to rest.
  for (int k = 0; k < 15; ++k) ASSERT_TRUE(cycles.run(now_s += 0.2, false));
  commands = velocity_commands();
  EXPECT_EQ(commands.back().as<player_position2d_cmd_vel_t>().vel.px, 0.0);
  EXPECT_EQ(commands.back().as<player_position2d_cmd_vel_t>().vel.pa, 0.0);

  // Shutdown: a stop for the motors, and every device unsubscribed.
  const std::size_t before = velocity_commands().size();
  driver->Shutdown();
  commands = velocity_commands();
  ASSERT_EQ(commands.size(), before + 1);
  EXPECT_EQ(commands.back().as<player_position2d_cmd_vel_t>().vel.px, 0.0);
  for (const player_devaddr_t& d : {kInput, kOutput, kLaser, kLeft, kRight}) EXPECT_EQ(pd::subscribers(d), 0);
  delete driver;
}

TEST(DriverAdapter, APlannerGoalCommandSetsTheGoalToo) {
  Driver* driver = start_driver("leader", true);
  ASSERT_NE(driver, nullptr);
  player_planner_cmd_t goal{};
  goal.goal.px = 8.0;
  goal.goal.py = 0.5;
  pd::deliver(kPlanner, PLAYER_MSGTYPE_CMD, PLAYER_PLANNER_CMD_GOAL, &goal, sizeof goal);
  Cycles cycles(true);
  ASSERT_TRUE(cycles.run(0.1));
  const player_planner_data_t planner = last_planner_state();
  EXPECT_EQ(planner.goal.px, 8.0);
  EXPECT_EQ(planner.goal.py, 0.5);
  driver->Shutdown();
  delete driver;
}

}  // namespace
