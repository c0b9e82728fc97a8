// Map files: map_server YAML with PGM or PNG images, Stage bitmaps, and every rejected case.
#include "formation/maps/load_map.h"

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <gtest/gtest.h>
#include <stb_image_write.h>

namespace formation {
namespace {

namespace fs = std::filesystem;

class MapFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("formation_maps_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // A binary PGM (P5) of `width` x `rows.size()`, rows from the top.
  std::string write_pgm(const std::string& name, int width, const std::vector<std::vector<int>>& rows) const {
    std::ofstream out(path(name), std::ios::binary);
    out << "P5\n" << width << " " << rows.size() << "\n255\n";
    for (const auto& row : rows) {
      for (const int v : row) out.put(static_cast<char>(v));
    }
    return path(name);
  }

  std::string write_png(const std::string& name, int width, int height, const std::vector<std::uint8_t>& grey) const {
    EXPECT_NE(stbi_write_png(path(name).c_str(), width, height, 1, grey.data(), width), 0);
    return path(name);
  }

  std::string write_text(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
    return path(name);
  }

  void expect_rejected(const std::string& yaml, const std::vector<std::string>& parts) {
    write_pgm("map.pgm", 2, {{0, 254}, {205, 0}});
    const std::string file = write_text("bad.yaml", yaml);
    try {
      load_map_server_yaml(file);
      FAIL() << "accepted:\n" << yaml;
    } catch (const ConfigError& error) {
      const std::string message = error.what();
      EXPECT_EQ(message.rfind(file, 0), 0u) << message;
      for (const std::string& part : parts) {
        EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
      }
    }
  }

  fs::path dir_;
};

TEST_F(MapFiles, PgmFollowsMapServerSemanticsWithRowsFlipped) {
  // Top row: black, white, mid grey; bottom row: white, white, black.
  write_pgm("map.pgm", 3, {{0, 254, 205}, {254, 254, 0}});
  const OccupancyMap map =
      load_map_server_yaml(write_text("map.yaml", "image: map.pgm\nresolution: 0.5\norigin: [-1.0, 2.0, 0.0]\n"));
  EXPECT_EQ(map.geometry.width, 3);
  EXPECT_EQ(map.geometry.height, 2);
  EXPECT_EQ(map.geometry.resolution_m, 0.5);
  EXPECT_EQ(map.geometry.origin_world_m, Eigen::Vector2d(-1.0, 2.0));
  // The image's top row is the map's upper row (y = 1).
  EXPECT_EQ(map.at({0, 1}), CellOccupancy::kOccupied);
  EXPECT_EQ(map.at({1, 1}), CellOccupancy::kFree);
  EXPECT_EQ(map.at({2, 1}), CellOccupancy::kUnknown);  // p = 50/255 between the thresholds
  EXPECT_EQ(map.at({2, 0}), CellOccupancy::kOccupied);
  EXPECT_TRUE(map.occupied_at_point({-0.75, 2.75}));   // cell (0, 1)
  EXPECT_FALSE(map.occupied_at_point({-0.25, 2.25}));  // cell (1, 0)
  const OccupancyGrid grid = map.to_occupancy_grid();
  EXPECT_TRUE(grid.occupied({0, 1}));
  EXPECT_FALSE(grid.occupied({2, 1}));  // unknown is free for the planners
}

TEST_F(MapFiles, NegateAndThresholds) {
  write_pgm("map.pgm", 3, {{0, 255, 100}});
  const OccupancyMap map = load_map_server_yaml(write_text(
      "map.yaml", "image: map.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 1\noccupied_thresh: 0.9\nfree_thresh: 0.5\n"));
  EXPECT_EQ(map.at({0, 0}), CellOccupancy::kFree);      // p = 0
  EXPECT_EQ(map.at({1, 0}), CellOccupancy::kOccupied);  // p = 1
  EXPECT_EQ(map.at({2, 0}), CellOccupancy::kFree);      // p = 0.39 < 0.5
}

TEST_F(MapFiles, PngImagesAndPathsRelativeToTheYaml) {
  fs::create_directories(dir_ / "images");
  write_png("images/map.png", 2, 2, {0, 255, 255, 255});
  fs::create_directories(dir_ / "maps");
  const OccupancyMap map = load_map_server_yaml(
      write_text("maps/map.yaml", "image: ../images/map.png\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\nmode: trinary\n"));
  EXPECT_EQ(map.at({0, 1}), CellOccupancy::kOccupied);
  EXPECT_EQ(map.at({1, 0}), CellOccupancy::kFree);
}

TEST_F(MapFiles, StageBitmapIsStretchedToItsSizeAroundItsCentre) {
  // 10 x 10 pixels with a black border, stretched to 5 m x 5 m around (1, 2).
  std::vector<std::uint8_t> grey(100, 255);
  for (int k = 0; k < 10; ++k) grey[k] = grey[90 + k] = grey[10 * k] = grey[10 * k + 9] = 0;
  const OccupancyMap map = load_stage_bitmap(write_png("cave.png", 10, 10, grey), {5.0, 5.0}, {1.0, 2.0});
  EXPECT_EQ(map.geometry.resolution_m, 0.5);
  EXPECT_EQ(map.geometry.origin_world_m, Eigen::Vector2d(-1.5, -0.5));
  EXPECT_TRUE(map.occupied_at_point({-1.4, 2.0}));  // left border
  EXPECT_TRUE(map.occupied_at_point({1.0, 4.4}));   // top border
  EXPECT_FALSE(map.occupied_at_point({1.0, 2.0}));  // inside
}

TEST_F(MapFiles, StageBitmapRejectsBadSizeAndMissingImage) {
  std::vector<std::uint8_t> grey(4, 255);
  const std::string image = write_png("cave.png", 2, 2, grey);
  EXPECT_THROW(load_stage_bitmap(image, {0.0, 5.0}, {0.0, 0.0}), ConfigError);
  EXPECT_THROW(load_stage_bitmap(path("none.png"), {5.0, 5.0}, {0.0, 0.0}), ConfigError);
  // 2 x 2 pixels stretched to 10 km x 0.1 mm: square cells of 50 um, 2e8 x 2 of them.
  try {
    load_stage_bitmap(image, {10000.0, 0.0001}, {0.0, 0.0});
    FAIL();
  } catch (const ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("size"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("more than the 67108864 cells"), std::string::npos) << error.what();
  }
}

TEST_F(MapFiles, RefusesAnImageTooLargeFromItsHeaderBeforeDecodingIt) {
  // A PGM header claiming 423 x 4235151 pixels (1.8 GB) with four bytes of data: found by
  // the map loader's fuzzer, which ran out of memory while the decoder allocated it.
  write_text("huge.pgm", "P5\n423 4235151\n255\nabcd");
  expect_rejected("image: huge.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n",
                  {"image", "huge.pgm", "423 x 4235151", "more than the 67108864"});
  // Exactly at the bound the header is accepted, and the missing data is what is refused.
  write_text("short.pgm", "P5\n8192 8192\n255\nabcd");
  expect_rejected("image: short.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n",
                  {"image", "short.pgm", "truncated", "67108864 bytes of pixels, the file holds 4"});
}

TEST_F(MapFiles, RefusesATruncatedPgmWhoseMissingPixelsWouldBeUndefined) {
  // 3 x 2 pixels promised after a header with a comment, five given.
  write_text("cut.pgm", "P5\n# made by hand\n3 2\n255\n\xff\xff\xff\x01\x01");
  expect_rejected("image: cut.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n",
                  {"image", "cut.pgm", "truncated", "promises 6 bytes of pixels, the file holds 5"});
  // 16-bit samples take two bytes each: twelve bytes make the same image whole.
  write_text("wide.pgm", std::string("P5 3 2 65535\n") + std::string(12, '\xff'));
  const OccupancyMap map =
      load_map_server_yaml(write_text("wide.yaml", "image: wide.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n"));
  EXPECT_EQ(map.geometry.width, 3);
  EXPECT_EQ(map.geometry.height, 2);
  EXPECT_EQ(map.at({2, 1}), CellOccupancy::kFree);
}

// A colour PNM whose maxval runs into a control byte: the decoder would read its own way and
// then past the file's end (a fuzzer found it); the loader refuses it first.
TEST_F(MapFiles, RefusesABinaryPnmWhoseHeaderDoesNotParse) {
  write_text("odd.ppm", std::string("P6\n 444444 44 444\x05\x00\x00\x00") + "4444444444\n`" + std::string(1, '\0'));
  expect_rejected("image: odd.ppm\nresolution: 0.05\norigin: [0, 0, 0]\n",
                  {"image", "odd.ppm", "binary PNM header that does not parse"});
}

TEST_F(MapFiles, RejectsMissingOrUnreadableImages) {
  expect_rejected("resolution: 0.5\norigin: [0, 0, 0]\n", {"image", "missing"});
  expect_rejected("image: nothere.pgm\nresolution: 0.5\norigin: [0, 0, 0]\n", {"image", "nothere.pgm", "does not exist"});
  write_text("text.pgm", "this is not an image");
  expect_rejected("image: text.pgm\nresolution: 0.5\norigin: [0, 0, 0]\n", {"image", "cannot be decoded"});
  try {
    load_map_server_yaml(path("absent.yaml"));
    FAIL();
  } catch (const ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("absent.yaml"), std::string::npos);
  }
}

TEST_F(MapFiles, RejectsBadFields) {
  expect_rejected("image: map.pgm\norigin: [0, 0, 0]\n", {"resolution", "missing"});
  expect_rejected("image: map.pgm\nresolution: 0\norigin: [0, 0, 0]\n", {"resolution", "must be > 0"});
  expect_rejected("image: map.pgm\nresolution: fine\norigin: [0, 0, 0]\n", {"bad.yaml:2", "resolution", "'fine'"});
  expect_rejected("image: map.pgm\nresolution: 0.5\norigin: [0, 0]\n", {"origin", "[x, y, yaw]"});
  expect_rejected("image: map.pgm\nresolution: 0.5\norigin: [0, 0, 0.5]\n", {"origin[2]", "rotated", "0.5"});
  expect_rejected("image: map.pgm\nresolution: 0.5\norigin: [0, 0, 0]\nnegate: 2\n", {"negate", "0 or 1"});
  expect_rejected("image: map.pgm\nresolution: 0.5\norigin: [0, 0, 0]\noccupied_thresh: 1.5\n",
                  {"occupied_thresh", "[0, 1]", "1.5"});
  expect_rejected("image: map.pgm\nresolution: 0.5\norigin: [0, 0, 0]\nfree_thresh: 0.7\n",
                  {"free_thresh", "below occupied_thresh"});
  expect_rejected("image: map.pgm\nresolution: 0.5\norigin: [0, 0, 0]\nmode: raw\n", {"mode", "trinary", "'raw'"});
  expect_rejected("image: map.pgm\nresolution: 0.5\norigin: [0, 0, 0]\noccupied_tresh: 0.6\n",
                  {"occupied_tresh", "unknown key"});
}

}  // namespace
}  // namespace formation
