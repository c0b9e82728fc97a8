#include "harness/run/sweep_merge.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "formation/config/config_error.h"
#include "harness/run/experiment_runner.h"

namespace harness {
namespace {

using formation::ConfigError;
using Json = nlohmann::ordered_json;

RunOutcome parse_outcome(const std::string& text, const std::string& source, const std::string& field) {
  for (RunOutcome o : {RunOutcome::kSuccess, RunOutcome::kGracefulStop, RunOutcome::kTimeout, RunOutcome::kCollision}) {
    if (text == to_string(o)) return o;
  }
  throw ConfigError(source, field, "'" + text + "' is not an outcome (success, graceful_stop, timeout, collision)");
}

// j[key] as a T; `where` names it in messages (the key path from the file's root).
template <typename T>
T field_of(const Json& j, const std::string& source, const std::string& key, const std::string& where = "") {
  const std::string& name = where.empty() ? key : where;
  if (!j.contains(key)) throw ConfigError(source, name, "missing");
  try {
    return j.at(key).get<T>();
  } catch (const Json::exception&) {
    throw ConfigError(source, name, "has the wrong type: " + j.at(key).dump());
  }
}

double parse_real(const std::string& text, const std::string& source, const std::string& where) {
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE) throw ConfigError(source, where, "'" + text + "' is not a number");
  return value;
}

std::uint64_t parse_seed(const std::string& text, const std::string& source, const std::string& where) {
  errno = 0;
  char* end = nullptr;
  const unsigned long long value = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text[0] == '-' || *end != '\0' || errno == ERANGE) {
    throw ConfigError(source, where, "'" + text + "' is not a seed");
  }
  return value;
}

std::vector<SweepRun> read_runs_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path, "runs", "cannot be read (is this a sweep's directory?)");
  std::string line;
  const std::string expected = "seed,outcome,min_clearance_m,time_to_goal_s,sim_time_s";
  if (!std::getline(in, line) || line != expected) {
    throw ConfigError(path, "line 1", "expected the header '" + expected + "', got '" + line + "'");
  }
  std::vector<SweepRun> runs;
  for (std::size_t number = 2; std::getline(in, line); ++number) {
    const std::string where = "line " + std::to_string(number);
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (cells.size() != 5) throw ConfigError(path, where, "expected 5 fields, got " + std::to_string(cells.size()));
    SweepRun r;
    r.seed = parse_seed(cells[0], path, where + " seed");
    r.outcome = parse_outcome(cells[1], path, where + " outcome");
    r.min_clearance_m = parse_real(cells[2], path, where + " min_clearance_m");
    r.time_to_goal_s = parse_real(cells[3], path, where + " time_to_goal_s");
    r.sim_time_s = parse_real(cells[4], path, where + " sim_time_s");
    runs.push_back(r);
  }
  return runs;
}

std::string seed_range(std::uint64_t first, std::uint64_t last) {
  return first == last ? "seed " + std::to_string(first) : "seeds " + std::to_string(first) + "-" + std::to_string(last);
}

}  // namespace

SweepOutput read_sweep_output(const std::string& dir) {
  SweepOutput out;
  out.dir = dir;
  const std::string summary_path = dir + "/summary.json";
  std::ifstream in(summary_path);
  if (!in) throw ConfigError(summary_path, "summary", "cannot be read (is this a sweep's directory?)");
  Json j;
  try {
    j = Json::parse(in);
  } catch (const Json::parse_error& e) {
    throw ConfigError(summary_path, "summary", std::string("is not JSON: ") + e.what());
  }
  if (!j.is_object()) throw ConfigError(summary_path, "summary", "expected an object");
  SweepHeader& h = out.header;
  h.scenario_name = field_of<std::string>(j, summary_path, "scenario");
  h.scenario_file = field_of<std::string>(j, summary_path, "scenario_file");
  h.inputs_fingerprint = field_of<std::string>(j, summary_path, "inputs_fingerprint");
  h.build_fingerprint = field_of<std::string>(j, summary_path, "build_fingerprint");
  if (!j.contains("faults") || !j["faults"].is_object()) throw ConfigError(summary_path, "faults", "missing");
  h.faults_json = j["faults"].dump();
  h.replay_command = field_of<std::string>(j, summary_path, "replay");
  h.jobs = field_of<unsigned>(j, summary_path, "jobs");
  out.result.wall_time_s = field_of<double>(j, summary_path, "wall_time_s");

  out.result.runs = read_runs_csv(dir + "/runs.csv");
  SweepResult& result = out.result;
  if (result.runs.empty()) throw ConfigError(dir + "/runs.csv", "runs", "holds no runs");
  const std::uint64_t first_seed = field_of<std::uint64_t>(j, summary_path, "first_seed");
  for (std::size_t k = 0; k < result.runs.size(); ++k) {
    if (result.runs[k].seed != first_seed + k) {
      throw ConfigError(dir + "/runs.csv", "line " + std::to_string(k + 2) + " seed",
                        std::to_string(result.runs[k].seed) + ", expected " + std::to_string(first_seed + k) +
                            " (a sweep's seeds follow from its first_seed)");
    }
  }
  count_outcomes(&result);
  // The summary's counts must be the rows' counts, or one of the two files is not this sweep's.
  const std::pair<const char*, std::size_t> counts[] = {{"runs", result.runs.size()},
                                                        {"successes", result.successes},
                                                        {"graceful_stops", result.graceful_stops},
                                                        {"timeouts", result.timeouts},
                                                        {"collisions", result.collisions}};
  for (const auto& [key, rows] : counts) {
    const std::size_t stated = field_of<std::size_t>(j, summary_path, key);
    if (stated != rows) {
      throw ConfigError(summary_path, key, std::to_string(stated) + ", but runs.csv has " + std::to_string(rows));
    }
  }
  if (!j.contains("failed_runs") || !j["failed_runs"].is_array()) throw ConfigError(summary_path, "failed_runs", "missing");
  for (std::size_t k = 0; k < j["failed_runs"].size(); ++k) {
    const Json& f = j["failed_runs"][k];
    const std::string key = "failed_runs[" + std::to_string(k) + "]";
    if (!f.is_object()) throw ConfigError(summary_path, key, "expected an object");
    const std::uint64_t seed = field_of<std::uint64_t>(f, summary_path, "seed", key + ".seed");
    if (seed < first_seed || seed - first_seed >= result.runs.size()) {
      throw ConfigError(summary_path, key + ".seed", std::to_string(seed) + " is not a seed of this sweep");
    }
    SweepRun& run = result.runs[seed - first_seed];
    run.detail = field_of<std::string>(f, summary_path, "detail", key + ".detail");
    // A kept run's folder, named so the merged summary finds it wherever it is written: absolute.
    if (f.contains("replay_dir")) {
      const std::string kept = field_of<std::string>(f, summary_path, "replay_dir", key + ".replay_dir");
      run.replay_dir = std::filesystem::absolute(std::filesystem::path(dir) / kept).lexically_normal().string();
    }
  }
  return out;
}

SweepOutput merge_sweep_outputs(const std::vector<SweepOutput>& shards) {
  if (shards.empty()) throw ConfigError("<merge>", "shards", "none given");
  const SweepHeader& first = shards.front().header;
  for (const SweepOutput& shard : shards) {
    const std::pair<const char*, std::pair<std::string, std::string>> fields[] = {
        {"scenario", {first.scenario_name, shard.header.scenario_name}},
        {"scenario_file", {first.scenario_file, shard.header.scenario_file}},
        {"inputs_fingerprint", {first.inputs_fingerprint, shard.header.inputs_fingerprint}},
        {"faults", {first.faults_json, shard.header.faults_json}},
        {"replay", {first.replay_command, shard.header.replay_command}},
        {"build_fingerprint", {first.build_fingerprint, shard.header.build_fingerprint}}};
    for (const auto& [key, values] : fields) {
      if (values.first != values.second) {
        throw ConfigError(shard.dir + "/summary.json", key,
                          "'" + values.second + "' differs from shard " + shards.front().dir + "'s '" + values.first +
                              "': only shards of one sweep can be merged");
      }
    }
  }
  std::vector<const SweepOutput*> by_seed;
  for (const SweepOutput& shard : shards) by_seed.push_back(&shard);
  std::stable_sort(by_seed.begin(), by_seed.end(), [](const SweepOutput* a, const SweepOutput* b) {
    return a->result.runs.front().seed < b->result.runs.front().seed;
  });
  for (std::size_t k = 1; k < by_seed.size(); ++k) {
    const SweepOutput& a = *by_seed[k - 1];
    const SweepOutput& b = *by_seed[k];
    const std::uint64_t a_first = a.result.runs.front().seed, a_last = a.result.runs.back().seed;
    const std::uint64_t b_first = b.result.runs.front().seed, b_last = b.result.runs.back().seed;
    if (b_first <= a_last) {
      throw ConfigError(b.dir, "seeds",
                        seed_range(b_first, b_last) + " overlap shard " + a.dir + "'s " + seed_range(a_first, a_last) +
                            " in " + seed_range(b_first, std::min(a_last, b_last)));
    }
    if (b_first > a_last + 1) {
      throw ConfigError(b.dir, "seeds",
                        seed_range(a_last + 1, b_first - 1) + " are missing between shard " + a.dir + " (" +
                            seed_range(a_first, a_last) + ") and this one (" + seed_range(b_first, b_last) + ")");
    }
  }
  SweepOutput merged;
  merged.dir = "<merged>";
  merged.header = first;
  merged.header.jobs = 0;
  for (const SweepOutput* shard : by_seed) {
    merged.header.jobs += shard->header.jobs;
    merged.header.shards.push_back(shard->dir);
    merged.result.wall_time_s += shard->result.wall_time_s;
    merged.result.runs.insert(merged.result.runs.end(), shard->result.runs.begin(), shard->result.runs.end());
  }
  count_outcomes(&merged.result);
  return merged;
}

}  // namespace harness
