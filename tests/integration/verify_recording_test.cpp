// formation-harness verify: a recording re-checked against its map finds contacts the
// recorded poses show, and motions through walls or robots between two records.
#include "harness/run/verify_recording.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "harness/run/run_outputs.h"
#include "harness/scenario/load_scenario.h"

namespace harness {
namespace {

class Recordings : public ::testing::Test {
 protected:
  void SetUp() override {
    scenario_ = load_scenario(std::string(FORMATION_SOURCE_DIR) + "/maps/demo/narrowing_corridor.scenario.yaml");
    path_ = (std::filesystem::temp_directory_path() /
             ("formation_recording_" + std::to_string(::getpid()) + "_" +
              ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".csv"))
                .string();
  }
  void TearDown() override { std::filesystem::remove(path_); }

  // Rows of "time,robot,x,y,theta" expanded to the full column set.
  const std::string& write(const std::vector<std::string>& rows) {
    std::ofstream out(path_);
    out << kTrajectoryCsvHeader << "\n";
    for (const std::string& row : rows) out << row << ",0,0,0,0,0,0,0\n";
    return path_;
  }

  Scenario scenario_;
  std::string path_;
};

TEST_F(Recordings, ClearRecordingIsCollisionFree) {
  const RecordingVerdict v = verify_recording(
      scenario_, write({"0,leader,0,0,0", "0,left,-1.2,0.9,0", "0,right,-1.2,-0.9,0", "0.1,leader,0.05,0,0",
                        "0.1,left,-1.15,0.9,0", "0.1,right,-1.15,-0.9,0"}));
  EXPECT_TRUE(v.collision_free) << v.first_contact;
  EXPECT_EQ(v.samples, 6u);
  EXPECT_NEAR(v.min_clearance_m, 2.0 - 0.9 - 0.25, 0.06);  // the left follower to the corridor wall
  // The nearest pair is the leader and a follower, offset 1.2 m back and 0.9 m aside.
  EXPECT_NEAR(v.min_inter_robot_distance_m, std::hypot(1.2 - 0.51, 0.9 - 0.50), 1e-9);
}

TEST_F(Recordings, RobotsOverlappingAtARecordAreFound) {
  const RecordingVerdict v = verify_recording(scenario_, write({"0,leader,0,0,0", "0,left,0.3,0,0", "0,right,-1.2,-0.9,0"}));
  EXPECT_FALSE(v.collision_free);
  EXPECT_NE(v.first_contact.find("'leader' and 'left' touch"), std::string::npos) << v.first_contact;
}

TEST_F(Recordings, MotionThroughAWallBetweenRecordsIsFound) {
  // The left follower jumps across the corridor's upper wall (y in [2.0, 2.2]) between
  // two records: both records are clear, the motion is not.
  const RecordingVerdict v = verify_recording(
      scenario_, write({"0,leader,0,0,0", "0,left,0,1.6,0", "0,right,-1.2,-0.9,0", "0.1,leader,0,0,0",
                        "0.1,left,0,2.6,0", "0.1,right,-1.2,-0.9,0"}));
  EXPECT_FALSE(v.collision_free);
  EXPECT_NE(v.first_contact.find("'left' passes through a wall"), std::string::npos) << v.first_contact;
}

TEST_F(Recordings, RobotsPassingThroughEachOtherBetweenRecordsAreFound) {
  const RecordingVerdict v = verify_recording(
      scenario_, write({"0,leader,1,0,0", "0,left,-1,0,0", "0,right,-1.2,-1.2,0", "0.1,leader,-1,0,0",
                        "0.1,left,1,0,0", "0.1,right,-1.2,-1.2,0"}));
  EXPECT_FALSE(v.collision_free);
  EXPECT_NE(v.first_contact.find("'leader' and 'left' meet"), std::string::npos) << v.first_contact;
}

TEST_F(Recordings, MalformedRecordingsAreRejectedWithTheirLine) {
  std::ofstream(path_) << "time,robot\n";
  EXPECT_THROW(verify_recording(scenario_, path_), formation::ConfigError);
  try {
    verify_recording(scenario_, write({"0,leader,0,0,0", "0,ghost,0,0,0"}));
    FAIL();
  } catch (const formation::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(":3: robot: no robot 'ghost'"), std::string::npos) << e.what();
  }
  try {
    verify_recording(scenario_, write({"0,leader,zero,0,0"}));
    FAIL();
  } catch (const formation::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(":2: x_m: expected a number, got 'zero'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace harness
