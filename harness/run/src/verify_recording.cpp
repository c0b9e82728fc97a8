#include "harness/run/verify_recording.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

#include "formation/config/config_error.h"
#include "harness/run/run_outputs.h"
#include "harness/verify/collision_world.h"

namespace harness {
namespace {

struct Record {
  double time_s;
  formation::Pose2 pose;
};

}  // namespace

RecordingVerdict verify_recording(const Scenario& scenario, const std::string& trajectory_csv) {
  using formation::ConfigError;
  std::ifstream in(trajectory_csv);
  if (!in) throw ConfigError(trajectory_csv, "<file>", "cannot be read");
  std::string line;
  if (!std::getline(in, line) || line != kTrajectoryCsvHeader) {
    throw ConfigError(trajectory_csv + ":1", "<header>", "expected '" + std::string(kTrajectoryCsvHeader) + "'");
  }
  const auto& names = scenario.formation.formation.robot_names;
  std::map<std::string, std::size_t> index_of;
  for (std::size_t k = 0; k < names.size(); ++k) index_of[names[k]] = k;

  // Records by time, each time holding every robot's pose.
  std::map<double, std::vector<std::optional<formation::Pose2>>> frames;
  std::size_t line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string where = trajectory_csv + ":" + std::to_string(line_number);
    std::vector<std::string> fields;
    std::stringstream row(line);
    for (std::string field; std::getline(row, field, ',');) fields.push_back(field);
    if (fields.size() != kTrajectoryCsvColumns) {
      throw ConfigError(where, "<row>",
                        "expected " + std::to_string(kTrajectoryCsvColumns) + " columns, got " + std::to_string(fields.size()));
    }
    const auto number = [&](std::size_t column, const char* name) {
      char* end = nullptr;
      const double value = std::strtod(fields[column].c_str(), &end);
      if (end == fields[column].c_str() || *end != '\0' || std::isnan(value)) {
        throw ConfigError(where, name, "expected a number, got '" + fields[column] + "'");
      }
      return value;
    };
    const auto robot = index_of.find(fields[1]);
    if (robot == index_of.end()) throw ConfigError(where, "robot", "no robot '" + fields[1] + "' in the scenario's formation");
    std::vector<std::optional<formation::Pose2>>& frame = frames[number(0, "time_s")];
    frame.resize(names.size());
    frame[robot->second] = formation::Pose2{{number(2, "x_m"), number(3, "y_m")}, number(4, "theta_rad")};
  }

  const CollisionWorld world(scenario.world_map, 1.0);
  const auto footprint = [&](const formation::Pose2& pose) {
    return place(scenario.formation.robot.footprint, pose);
  };
  RecordingVerdict verdict;
  verdict.min_clearance_m = std::numeric_limits<double>::infinity();
  verdict.min_inter_robot_distance_m = std::numeric_limits<double>::infinity();
  const auto contact = [&](const std::string& what, double time_s) {
    if (!verdict.collision_free) return;
    verdict.collision_free = false;
    std::ostringstream text;
    text << what << " at t = " << time_s << " s";
    verdict.first_contact = text.str();
  };
  const std::vector<std::optional<formation::Pose2>>* previous = nullptr;
  for (const auto& [time_s, frame] : frames) {
    for (std::size_t k = 0; k < frame.size(); ++k) {
      if (!frame[k]) continue;
      ++verdict.samples;
      const double clearance = world.clearance_m(footprint(*frame[k]));
      verdict.min_clearance_m = std::min(verdict.min_clearance_m, clearance);
      if (clearance <= 0.0) contact("robot '" + names[k] + "' touches a wall", time_s);
      if (previous && (*previous)[k] && world.sweep(footprint(*(*previous)[k]), *frame[k]).collides) {
        contact("robot '" + names[k] + "' passes through a wall", time_s);
      }
      for (std::size_t j = 0; j < k; ++j) {
        if (!frame[j]) continue;
        const double d = CollisionWorld::distance_between(footprint(*frame[j]), footprint(*frame[k]));
        verdict.min_inter_robot_distance_m = std::min(verdict.min_inter_robot_distance_m, d);
        if (d <= 0.0) contact("robots '" + names[j] + "' and '" + names[k] + "' touch", time_s);
        if (previous && (*previous)[j] && (*previous)[k] &&
            CollisionWorld::sweep_pair(footprint(*(*previous)[j]), *frame[j], footprint(*(*previous)[k]), *frame[k])
                .collides) {
          contact("robots '" + names[j] + "' and '" + names[k] + "' meet", time_s);
        }
      }
    }
    previous = &frame;
  }
  return verdict;
}

}  // namespace harness
