// formation-goal: sends a goal to the formation's leader through its `formation` driver's
// position2d (PLAYER_POSITION2D_CMD_POS) and prints the team's progress until the leader is
// within the tolerance of the goal, or the time runs out. Exit status 0 = reached with no
// robot ever stalled against an obstacle, 1 = not reached in time or a robot stalled, 2 =
// bad arguments or no connection.
//
//   formation-goal X Y [--yaw DEG] [--leader HOST:PORT:INDEX] [--robot HOST:PORT:INDEX ...]
//                  [--tolerance M] [--timeout S]
#include <libplayerc/playerc.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace {

struct Address {
  std::string host = "localhost";
  int port = 6665;
  int index = 0;
};

Address parse_address(const std::string& text) {
  Address a;
  const std::size_t first = text.find(':'), last = text.rfind(':');
  if (first == std::string::npos || first == last) throw CLI::ValidationError("address", "expected HOST:PORT:INDEX, got " + text);
  a.host = text.substr(0, first);
  a.port = std::stoi(text.substr(first + 1, last - first - 1));
  a.index = std::stoi(text.substr(last + 1));
  return a;
}

struct Robot {
  Address address;
  playerc_client_t* client = nullptr;
  playerc_position2d_t* position = nullptr;
};

bool connect(Robot* robot) {
  robot->client = playerc_client_create(nullptr, robot->address.host.c_str(), robot->address.port);
  if (playerc_client_connect(robot->client) != 0) return false;
  robot->position = playerc_position2d_create(robot->client, robot->address.index);
  return playerc_position2d_subscribe(robot->position, PLAYERC_OPEN_MODE) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Sends a goal to the formation's leader and prints the team's progress."};
  double x = 0.0, y = 0.0, yaw_deg = 0.0, tolerance_m = 0.5, timeout_s = 300.0;
  std::string leader_text = "localhost:6665:0";
  std::vector<std::string> robot_texts;
  app.add_option("x", x, "goal x, world [m]")->required();
  app.add_option("y", y, "goal y, world [m]")->required();
  app.add_option("--yaw", yaw_deg, "goal heading [deg]");
  app.add_option("--leader", leader_text, "the leader's formation position2d, HOST:PORT:INDEX")->capture_default_str();
  app.add_option("--robot", robot_texts, "another robot's formation position2d to report, HOST:PORT:INDEX");
  app.add_option("--tolerance", tolerance_m, "done when the leader is this close to the goal [m]")->capture_default_str();
  app.add_option("--timeout", timeout_s, "give up after this long [s]")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error) == 0 ? 0 : 2;
  }

  std::vector<Robot> robots;
  try {
    robots.push_back({parse_address(leader_text)});
    for (const std::string& text : robot_texts) robots.push_back({parse_address(text)});
  } catch (const std::exception& error) {
    std::fprintf(stderr, "formation-goal: %s\n", error.what());
    return 2;
  }
  for (Robot& robot : robots) {
    if (!connect(&robot)) {
      std::fprintf(stderr, "formation-goal: %s:%d position2d %d: %s\n", robot.address.host.c_str(), robot.address.port,
                   robot.address.index, playerc_error_str());
      return 2;
    }
  }
  playerc_position2d_set_cmd_pose(robots.front().position, x, y, yaw_deg * M_PI / 180.0, 1);
  std::printf("goal (%.2f, %.2f) m sent to the leader at %s\n", x, y, leader_text.c_str());

  double start_s = -1.0, last_print_s = -1.0;
  int status = 1;
  std::vector<int> stalled_reads(robots.size(), 0);  // reads in which a robot pushed against something
  for (;;) {
    for (std::size_t k = 0; k < robots.size(); ++k) {
      playerc_client_read(robots[k].client);
      if (robots[k].position->stall) ++stalled_reads[k];
    }
    const playerc_position2d_t* leader = robots.front().position;
    const double now_s = leader->info.datatime;
    if (start_s < 0.0) start_s = now_s;
    const double distance_m = std::hypot(x - leader->px, y - leader->py);
    if (now_s - last_print_s >= 1.0) {
      last_print_s = now_s;
      std::printf("t = %6.1f s  leader (%6.2f, %6.2f) %5.2f m to go", now_s - start_s, leader->px, leader->py, distance_m);
      for (std::size_t k = 1; k < robots.size(); ++k) {
        std::printf("  robot %zu (%6.2f, %6.2f)", k, robots[k].position->px, robots[k].position->py);
      }
      std::printf("\n");
      std::fflush(stdout);
    }
    if (distance_m <= tolerance_m) {
      std::printf("goal reached after %.1f s\n", now_s - start_s);
      for (std::size_t k = 0; k < robots.size(); ++k) {
        std::printf("robot %zu: %s\n", k, stalled_reads[k] == 0 ? "never stalled" : "STALLED against an obstacle");
        if (stalled_reads[k] != 0) status = 1;
      }
      if (std::all_of(stalled_reads.begin(), stalled_reads.end(), [](int n) { return n == 0; })) status = 0;
      break;
    }
    if (now_s - start_s > timeout_s) {
      std::printf("goal not reached in %.0f s\n", timeout_s);
      break;
    }
  }
  for (Robot& robot : robots) {
    playerc_position2d_unsubscribe(robot.position);
    playerc_position2d_destroy(robot.position);
    playerc_client_disconnect(robot.client);
    playerc_client_destroy(robot.client);
  }
  return status;
}
