// The Player 3.x adapter of the formation stack: moves messages between Player and
// formation::driver::DriverCore, which holds every decision. Built as the plugin
// libformationdriver when Player is found; CI compiles it against a stand-in of the
// Player declarations it uses (tests/player_standin).
//
// cfg options: plugin/driver/README.md.
#include <libplayercore/playercore.h>

#include <unistd.h>

#include <cstring>
#include <exception>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "formation/config/config_error.h"
#include "formation/driver/driver_core.h"

namespace {

// How often the driver logs its own timing (DriverTiming), on its clock [s].
constexpr double kTimingLogPeriod_s = 10.0;
// A follower still waiting for its inputs this long after it began to is logged [s]: at a
// server's start its teammates take a few cycles to be heard.
constexpr double kWaitLoggedAfter_s = 5.0;
// The laser's geometry is asked for this many times, this far apart [us], before the
// driver takes the laser to sit at the robot's centre: a laser driver that forwards the
// request (rangertolaser to Stage's ranger) may not have it yet while the server starts on
// a busy computer.
constexpr int kGeometryRequests = 40;
constexpr useconds_t kGeometryRetry_us = 250000;

using formation::driver::DriverCore;
using formation::driver::DriverCycle;
using formation::driver::PlayerLaserScan;
using formation::driver::PlayerPose2d;

// The driver block's options, as the seam reads them.
class PlayerCfgSource : public formation::driver::CfgSource {
 public:
  PlayerCfgSource(ConfigFile* cf, int section) : cf_(cf), section_(section) {}
  int value_count(const std::string& name) const override { return cf_->GetTupleCount(section_, name.c_str()); }
  std::string value(const std::string& name, int index) const override {
    const char* text = cf_->ReadTupleString(section_, name.c_str(), index, "");
    return text ? text : "";
  }
  std::string where() const override { return "formation driver (cfg section " + std::to_string(section_) + ")"; }
  std::string file_value(const std::string& name) const override {
    const char* path = cf_->ReadFilename(section_, name.c_str(), "");
    return path ? path : "";
  }

 private:
  ConfigFile* cf_;
  int section_;
};

PlayerPose2d to_pose(const player_pose2d_t& p) { return {p.px, p.py, p.pa}; }

class FormationDriver : public ThreadedDriver {
 public:
  FormationDriver(ConfigFile* cf, int section);

  int MainSetup() override;
  void MainQuit() override;
  int ProcessMessage(QueuePointer& resp_queue, player_msghdr* hdr, void* data) override;

 private:
  void Main() override;
  bool Connect(const player_devaddr_t& addr, const char* what, Device** device);
  void PublishCycle(const DriverCycle& cycle);
  void SendVelocity(double v_mps, double w_radps);

  std::unique_ptr<DriverCore> core_;
  // Provided.
  player_devaddr_t position_addr_{};
  player_devaddr_t used_laser_addr_{};
  player_devaddr_t planner_addr_{};
  bool provides_used_laser_ = false;
  bool provides_planner_ = false;
  // Required.
  player_devaddr_t input_addr_{}, output_addr_{}, laser_addr_{};
  Device* input_ = nullptr;
  Device* output_ = nullptr;
  Device* laser_ = nullptr;
  struct Teammate {
    formation::RobotIndex robot;
    std::string name;
    player_devaddr_t addr;
    Device* device = nullptr;
  };
  std::vector<Teammate> teammates_;
  formation::Pose2 T_robot_laser_;
  bool active_ = false;
  DriverCycle last_cycle_;
};

FormationDriver::FormationDriver(ConfigFile* cf, int section) : ThreadedDriver(cf, section, true) {
  try {
    const PlayerCfgSource source(cf, section);
    core_ = std::make_unique<DriverCore>(formation::driver::parse_driver_options(source));
  } catch (const std::exception& error) {
    PLAYER_ERROR1("formation: %s", error.what());
    SetError(-1);
    return;
  }
  const formation::driver::DriverOptions& options = core_->options();

  if (cf->ReadDeviceAddr(&position_addr_, section, "provides", PLAYER_POSITION2D_CODE, -1, nullptr) != 0 ||
      AddInterface(position_addr_) != 0) {
    PLAYER_ERROR("formation: provides: needs a position2d interface");
    SetError(-1);
    return;
  }
  if (cf->ReadDeviceAddr(&used_laser_addr_, section, "provides", PLAYER_LASER_CODE, -1, nullptr) == 0) {
    if (AddInterface(used_laser_addr_) != 0) {
      SetError(-1);
      return;
    }
    provides_used_laser_ = true;
  }
  if (cf->ReadDeviceAddr(&planner_addr_, section, "provides", PLAYER_PLANNER_CODE, -1, nullptr) == 0) {
    if (!options.is_leader) {
      PLAYER_ERROR1("formation: provides: a planner interface is for the leader; '%s' is a follower",
                    options.robot_name.c_str());
      SetError(-1);
      return;
    }
    if (AddInterface(planner_addr_) != 0) {
      SetError(-1);
      return;
    }
    provides_planner_ = true;
  }

  const struct {
    player_devaddr_t* addr;
    int code;
    const char* key;
    const char* what;
  } required[] = {{&input_addr_, PLAYER_POSITION2D_CODE, "input", "an \"input\" position2d (pose and velocity)"},
                  {&output_addr_, PLAYER_POSITION2D_CODE, "output", "an \"output\" position2d (velocity sink)"},
                  {&laser_addr_, PLAYER_LASER_CODE, nullptr, "a laser"}};
  for (const auto& r : required) {
    if (cf->ReadDeviceAddr(r.addr, section, "requires", r.code, -1, r.key) != 0) {
      PLAYER_ERROR1("formation: requires: missing %s", r.what);
      SetError(-1);
      return;
    }
  }
  // One position2d per teammate, keyed by its name in the formation.
  const auto& names = options.formation.formation.robot_names;
  for (formation::RobotIndex k = 0; k < names.size(); ++k) {
    if (k == options.self) continue;
    Teammate mate{k, names[k], {}, nullptr};
    if (cf->ReadDeviceAddr(&mate.addr, section, "requires", PLAYER_POSITION2D_CODE, -1, names[k].c_str()) != 0) {
      PLAYER_ERROR2("formation: requires: missing the position2d of teammate '%s' (key \"%s:...:position2d:N\")",
                    names[k].c_str(), names[k].c_str());
      SetError(-1);
      return;
    }
    teammates_.push_back(mate);
  }
}

bool FormationDriver::Connect(const player_devaddr_t& addr, const char* what, Device** device) {
  if (!(*device = deviceTable->GetDevice(addr))) {
    PLAYER_ERROR1("formation: unable to locate the %s device", what);
    return false;
  }
  if ((*device)->Subscribe(InQueue) != 0) {
    PLAYER_ERROR1("formation: unable to subscribe to the %s device", what);
    *device = nullptr;
    return false;
  }
  return true;
}

int FormationDriver::MainSetup() {
  if (!Connect(input_addr_, "input", &input_)) return -1;
  if (!Connect(output_addr_, "output", &output_)) return -1;
  if (!Connect(laser_addr_, "laser", &laser_)) return -1;
  for (Teammate& mate : teammates_) {
    const std::string what = "teammate '" + mate.name + "'";
    if (!Connect(mate.addr, what.c_str(), &mate.device)) return -1;
  }
  // Where the laser sits on the robot.
  // A threaded request: MainSetup runs in this driver's thread, and the laser's driver must
  // answer from its own (an unthreaded request would run Stage's update here, beside the
  // server's, and deadlock).
  for (int request = 1; request <= kGeometryRequests; ++request) {
    std::unique_ptr<Message> reply(
        laser_->Request(InQueue, PLAYER_MSGTYPE_REQ, PLAYER_LASER_REQ_GET_GEOM, nullptr, 0, nullptr));
    if (reply && reply->GetHeader()->type == PLAYER_MSGTYPE_RESP_ACK &&
        reply->GetHeader()->size >= sizeof(player_laser_geom_t)) {
      const auto* geom = static_cast<player_laser_geom_t*>(reply->GetPayload());
      T_robot_laser_ = formation::Pose2{{geom->pose.px, geom->pose.py}, geom->pose.pyaw};
      return 0;
    }
    if (request < kGeometryRequests) usleep(kGeometryRetry_us);
  }
  PLAYER_WARN1("formation: the laser gave no geometry in %d requests; assuming it at the robot's centre",
               kGeometryRequests);
  return 0;
}

void FormationDriver::MainQuit() {
  if (output_) SendVelocity(0.0, 0.0);
  for (Teammate& mate : teammates_) {
    if (mate.device) mate.device->Unsubscribe(InQueue);
  }
  for (Device* device : {laser_, output_, input_}) {
    if (device) device->Unsubscribe(InQueue);
  }
}

void FormationDriver::SendVelocity(double v_mps, double w_radps) {
  player_position2d_cmd_vel_t cmd;
  std::memset(&cmd, 0, sizeof cmd);
  cmd.vel.px = v_mps;
  cmd.vel.pa = w_radps;
  cmd.state = 1;
  output_->PutMsg(InQueue, PLAYER_MSGTYPE_CMD, PLAYER_POSITION2D_CMD_VEL, &cmd, sizeof cmd, nullptr);
}

int FormationDriver::ProcessMessage(QueuePointer& resp_queue, player_msghdr* hdr, void* data) {
  if (Message::MatchMessage(hdr, PLAYER_MSGTYPE_DATA, PLAYER_POSITION2D_DATA_STATE, input_addr_)) {
    const auto* state = static_cast<player_position2d_data_t*>(data);
    core_->on_own_state(hdr->timestamp, to_pose(state->pos), to_pose(state->vel));
    // One device as both input and output: its pose is the odometry too.
    if (Device::MatchDeviceAddress(input_addr_, output_addr_)) core_->on_odometry(hdr->timestamp, to_pose(state->pos));
    // Our own position2d carries the robot's state, so teammates and clients see it.
    player_position2d_data_t out = *state;
    Publish(position_addr_, PLAYER_MSGTYPE_DATA, PLAYER_POSITION2D_DATA_STATE, &out, sizeof out, &hdr->timestamp);
    return 0;
  }
  if (Message::MatchMessage(hdr, PLAYER_MSGTYPE_DATA, PLAYER_POSITION2D_DATA_STATE, output_addr_)) {
    // The robot base's dead-reckoned pose (used unless the block says `odometry none`).
    const auto* state = static_cast<player_position2d_data_t*>(data);
    core_->on_odometry(hdr->timestamp, to_pose(state->pos));
    return 0;
  }
  if (Message::MatchMessage(hdr, PLAYER_MSGTYPE_DATA, PLAYER_LASER_DATA_SCAN, laser_addr_)) {
    const auto* scan = static_cast<player_laser_data_t*>(data);
    PlayerLaserScan converted;
    converted.min_angle_rad = scan->min_angle;
    converted.resolution_rad = scan->resolution;
    converted.max_range_m = scan->max_range;
    converted.ranges_m.assign(scan->ranges, scan->ranges + scan->ranges_count);
    core_->on_scan(hdr->timestamp, converted, T_robot_laser_);
    return 0;
  }
  for (const Teammate& mate : teammates_) {
    if (Message::MatchMessage(hdr, PLAYER_MSGTYPE_DATA, PLAYER_POSITION2D_DATA_STATE, mate.addr)) {
      const auto* state = static_cast<player_position2d_data_t*>(data);
      core_->on_teammate_state(mate.robot, hdr->timestamp, to_pose(state->pos), to_pose(state->vel));
      return 0;
    }
  }
  if (Message::MatchMessage(hdr, PLAYER_MSGTYPE_CMD, PLAYER_POSITION2D_CMD_POS, position_addr_)) {
    const auto* cmd = static_cast<player_position2d_cmd_pos_t*>(data);
    core_->set_goal({{cmd->pos.px, cmd->pos.py}, cmd->pos.pa});
    return 0;
  }
  if (Message::MatchMessage(hdr, PLAYER_MSGTYPE_CMD, PLAYER_POSITION2D_CMD_VEL, position_addr_)) {
    // Passes through while the formation is idle; a driving formation owns the motors.
    if (!active_) {
      output_->PutMsg(InQueue, PLAYER_MSGTYPE_CMD, PLAYER_POSITION2D_CMD_VEL, data, hdr->size, nullptr);
    }
    return 0;
  }
  if (provides_planner_ && Message::MatchMessage(hdr, PLAYER_MSGTYPE_CMD, PLAYER_PLANNER_CMD_GOAL, planner_addr_)) {
    const auto* cmd = static_cast<player_planner_cmd_t*>(data);
    core_->set_goal({{cmd->goal.px, cmd->goal.py}, cmd->goal.pa});
    return 0;
  }
  if (provides_planner_ &&
      Message::MatchMessage(hdr, PLAYER_MSGTYPE_REQ, PLAYER_PLANNER_REQ_GET_WAYPOINTS, planner_addr_)) {
    std::vector<player_pose2d_t> points;
    double length = 0.0;
    for (std::size_t k = 0; k < last_cycle_.waypoints_world_m.size(); ++k) {
      const Eigen::Vector2d& p = last_cycle_.waypoints_world_m[k];
      points.push_back({p.x(), p.y(), 0.0});
      if (k > 0) length += (p - last_cycle_.waypoints_world_m[k - 1]).norm();
    }
    player_planner_waypoints_req_t reply;
    std::memset(&reply, 0, sizeof reply);
    reply.waypoints_count = static_cast<uint32_t>(points.size());
    reply.waypoints = points.data();
    reply.waypoints_distance = length;
    Publish(planner_addr_, resp_queue, PLAYER_MSGTYPE_RESP_ACK, PLAYER_PLANNER_REQ_GET_WAYPOINTS, &reply);
    return 0;
  }
  // Requests to our position2d (geometry and the rest) go to the output device, those to
  // our laser to the real laser; the replies come back under our address.
  const struct {
    const player_devaddr_t& ours;
    Device* target;
  } forwards[] = {{position_addr_, output_}, {used_laser_addr_, laser_}};
  for (const auto& forward : forwards) {
    if (&forward.ours == &used_laser_addr_ && !provides_used_laser_) continue;
    if (!Message::MatchMessage(hdr, PLAYER_MSGTYPE_REQ, -1, forward.ours)) continue;
    Message* reply = forward.target->Request(InQueue, hdr->type, hdr->subtype, data, hdr->size, &hdr->timestamp);
    if (!reply) {
      PLAYER_WARN1("formation: failed to forward request %d", hdr->subtype);
      return -1;
    }
    player_msghdr_t* reply_header = reply->GetHeader();
    reply_header->addr = forward.ours;
    Publish(resp_queue, reply_header, reply->GetPayload());
    delete reply;
    return 0;
  }
  return -1;
}

void FormationDriver::PublishCycle(const DriverCycle& cycle) {
  if (provides_used_laser_ && cycle.used_scan) {
    const PlayerLaserScan& scan = *cycle.used_scan;
    std::vector<float> ranges(scan.ranges_m.begin(), scan.ranges_m.end());
    player_laser_data_t out;
    std::memset(&out, 0, sizeof out);
    out.min_angle = static_cast<float>(scan.min_angle_rad);
    out.resolution = static_cast<float>(scan.resolution_rad);
    out.max_angle = static_cast<float>(scan.min_angle_rad + scan.resolution_rad * (ranges.empty() ? 0 : ranges.size() - 1));
    out.max_range = static_cast<float>(scan.max_range_m);
    out.ranges_count = static_cast<uint32_t>(ranges.size());
    out.ranges = ranges.data();
    Publish(used_laser_addr_, PLAYER_MSGTYPE_DATA, PLAYER_LASER_DATA_SCAN, &out);
  }
  if (provides_planner_) {
    player_planner_data_t out;
    std::memset(&out, 0, sizeof out);
    out.valid = cycle.plan_valid ? 1 : 0;
    out.done = cycle.goal_reached ? 1 : 0;
    if (const auto& goal = core_->goal()) out.goal = {goal->position_world_m.x(), goal->position_world_m.y(), goal->heading_rad};
    out.waypoints_count = static_cast<uint32_t>(cycle.waypoints_world_m.size());
    out.waypoint_idx = cycle.waypoints_world_m.empty() || cycle.goal_reached ? -1 : 0;
    if (!cycle.waypoints_world_m.empty()) {
      const Eigen::Vector2d& next = cycle.waypoints_world_m.size() > 1 ? cycle.waypoints_world_m[1] : cycle.waypoints_world_m[0];
      out.waypoint = {next.x(), next.y(), 0.0};
    }
    Publish(planner_addr_, PLAYER_MSGTYPE_DATA, PLAYER_PLANNER_DATA_STATE, &out);
  }
}

void FormationDriver::Main() {
  formation::SafeStopReason reported = formation::SafeStopReason::kNone;
  double timing_logged_s = 0.0;
  bool waiting = false, wait_logged = false;
  double waiting_since_s = 0.0;
  for (;;) {
    usleep(2000);
    pthread_testcancel();
    ProcessMessages();
    double now_s = 0.0;
    GlobalTime->GetTimeDouble(&now_s);
    // Paced by the laser's data (DriverCore::cycle_due); the clock only while it is silent.
    if (!core_->cycle_due(now_s)) continue;
    last_cycle_ = core_->cycle(now_s);
    // The driver's own timing, every kTimingLogPeriod_s of its clock (Player's message level 1).
    if (now_s - timing_logged_s >= kTimingLogPeriod_s) {
      timing_logged_s = now_s;
      PLAYER_MSG2(1, "formation: '%s' %s", core_->options().robot_name.c_str(), core_->take_timing().describe().c_str());
    }
    active_ = last_cycle_.active;
    // A follower that waits long for its inputs is seen waiting, not silently idle.
    if (last_cycle_.waiting_for.empty()) {
      waiting = wait_logged = false;
    } else {
      if (!waiting) {
        waiting = true;
        waiting_since_s = now_s;
      }
      if (!wait_logged && now_s - waiting_since_s >= kWaitLoggedAfter_s) {
        wait_logged = true;
        PLAYER_WARN3("formation: '%s' has waited %.0f s for %s", core_->options().robot_name.c_str(),
                     now_s - waiting_since_s, last_cycle_.waiting_for.c_str());
      }
    }
    if (active_) SendVelocity(last_cycle_.command.px, last_cycle_.command.pa);
    if (last_cycle_.safe_stop != reported) {
      reported = last_cycle_.safe_stop;
      if (reported != formation::SafeStopReason::kNone) {
        const std::string why = reported == formation::SafeStopReason::kPlannerStop
                                    ? std::string("planner: ") + formation::to_string(last_cycle_.status)
                                    : formation::to_string(reported);
        PLAYER_WARN2("formation: '%s' stops safely: %s", core_->options().robot_name.c_str(), why.c_str());
      } else {
        PLAYER_MSG1(1, "formation: '%s' resumes", core_->options().robot_name.c_str());
      }
    }
    PublishCycle(last_cycle_);
  }
}

Driver* FormationDriver_Init(ConfigFile* cf, int section) { return new FormationDriver(cf, section); }

}  // namespace

extern "C" int player_driver_init(DriverTable* table) {
  table->AddDriver("formation", FormationDriver_Init);
  return 0;
}
