// The squared distance transform against the nearest obstacle found by trying every one.
#include "formation/planning/distance_transform.h"

#include <algorithm>
#include <random>

#include <gtest/gtest.h>

namespace formation {
namespace {

std::vector<std::int64_t> brute_force(const std::vector<std::uint8_t>& obstacle, int width, int height) {
  std::vector<std::int64_t> nearest(obstacle.size(), kNoObstacleSquaredCells);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      for (int oy = 0; oy < height; ++oy) {
        for (int ox = 0; ox < width; ++ox) {
          if (obstacle[oy * width + ox] == 0) continue;
          const std::int64_t d = std::int64_t{x - ox} * (x - ox) + std::int64_t{y - oy} * (y - oy);
          nearest[y * width + x] = std::min(nearest[y * width + x], d);
        }
      }
    }
  }
  return nearest;
}

TEST(SquaredDistanceTransform, IsTheNearestObstacleOnRandomGridsOfEveryShape) {
  std::mt19937 rng(3);
  const std::vector<std::pair<int, int>> shapes{{1, 1}, {1, 9}, {9, 1}, {13, 7}, {40, 31}};
  for (const auto& [width, height] : shapes) {
    for (const double density : {0.0, 0.02, 0.2, 0.9, 1.0}) {
      std::bernoulli_distribution occupied(density);
      std::vector<std::uint8_t> obstacle(static_cast<std::size_t>(width * height));
      for (auto& cell : obstacle) cell = occupied(rng) ? 1 : 0;
      ASSERT_EQ(squared_distance_transform(obstacle, width, height), brute_force(obstacle, width, height))
          << width << " x " << height << ", density " << density;
    }
  }
}

// Two obstacles whose parabolas meet exactly on a cell: both give its distance.
TEST(SquaredDistanceTransform, ACellHalfwayBetweenTwoObstaclesIsAsFarFromEither) {
  std::vector<std::uint8_t> row(9, 0);
  row[0] = row[8] = 1;
  const std::vector<std::int64_t> expected{0, 1, 4, 9, 16, 9, 4, 1, 0};
  EXPECT_EQ(squared_distance_transform(row, 9, 1), expected);
}

}  // namespace
}  // namespace formation
