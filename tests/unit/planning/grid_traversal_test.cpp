// The block walk against the cell walk: the same cells in the blocks it walks, entered at
// the same distances, and a local map whose scans walk blocks against one whose beams
// clear every cell they cross.
#include "formation/planning/grid_traversal.h"

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "formation/planning/local_obstacle_map.h"

namespace formation {
namespace {

struct Visit {
  CellIndex cell;
  double t_m;
};

int block_of(int v, int block_cells) { return static_cast<int>(std::floor(static_cast<double>(v) / block_cells)); }

// Random segments on a grid whose origin is off zero, crossing negative cells, with
// random blocks marked: the block walk visits, in order, the cells the cell walk visits
// in the marked blocks, and stops where a visit says so.
TEST(TraverseMarkedBlocks, VisitsTheCellWalksCellsInTheMarkedBlocks) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> coordinate(-6.0, 6.0), angle(-M_PI, M_PI), length(0.0, 9.0);
  std::bernoulli_distribution marked(0.3);
  const Eigen::Vector2d grid_origin(-0.37, 0.21);
  const double resolution = 0.05;
  for (const int block_cells : {1, 2, 4, 8}) {
    std::set<std::pair<int, int>> marks;
    for (int y = -40; y < 40; ++y) {
      for (int x = -40; x < 40; ++x) {
        if (marked(rng)) marks.insert({x, y});
      }
    }
    const auto is_marked = [&](int bx, int by) { return marks.count({bx, by}) != 0; };
    for (int ray = 0; ray < 400; ++ray) {
      const Eigen::Vector2d from(coordinate(rng), coordinate(rng));
      const double a = angle(rng);
      const Eigen::Vector2d direction(std::cos(a), std::sin(a));
      const double length_m = length(rng);
      // Stop at the fifth visited cell on a quarter of the rays.
      const std::size_t stop_after = ray % 4 == 0 ? 5 : std::numeric_limits<std::size_t>::max();
      std::vector<Visit> expected;
      traverse_cells(grid_origin, resolution, from, direction, length_m, [&](const CellIndex& c, double t_m) {
        if (!is_marked(block_of(c.x, block_cells), block_of(c.y, block_cells))) return true;
        expected.push_back({c, t_m});
        return expected.size() < stop_after;
      });
      std::vector<Visit> walked;
      traverse_marked_blocks(
          grid_origin, resolution, block_cells, from, direction, length_m,
          [&](const CellIndex& block) { return is_marked(block.x, block.y) ? BlockWalk::kCells : BlockWalk::kSkip; },
          [&](const CellIndex& c, double t_m) {
            walked.push_back({c, t_m});
            return walked.size() < stop_after;
          });
      ASSERT_EQ(walked.size(), expected.size()) << "ray " << ray << ", blocks of " << block_cells;
      for (std::size_t k = 0; k < walked.size(); ++k) {
        EXPECT_EQ(walked[k].cell, expected[k].cell) << "ray " << ray << ", cell " << k;
        EXPECT_NEAR(walked[k].t_m, expected[k].t_m, 1e-9) << "ray " << ray << ", cell " << k;
      }
    }
  }
}

TEST(TraverseMarkedBlocks, AStoppingBlockEndsTheWalk) {
  std::vector<CellIndex> walked;
  // Along +x from cell 0 of row 0, blocks of 4: block 2 (cells 8-11) stops the walk.
  traverse_marked_blocks(
      Eigen::Vector2d::Zero(), 1.0, 4, {0.5, 0.5}, {1.0, 0.0}, 20.0,
      [](const CellIndex& block) { return block.x == 2 ? BlockWalk::kStop : BlockWalk::kCells; },
      [&](const CellIndex& c, double) {
        walked.push_back(c);
        return true;
      });
  ASSERT_EQ(walked.size(), 8u);
  EXPECT_EQ(walked.back(), (CellIndex{7, 0}));
}

// The local map's scan rule, walked cell by cell on a set of occupied world cells: each
// beam clears the cells it crosses up to 1.5 cells short of its return (never the return's
// own cell), stopping where it leaves the window, and then marks its return.
class CellByCellLocalMap {
 public:
  CellByCellLocalMap(int size, double resolution_m) : size_(size), resolution_m_(resolution_m) {}

  void move_to(const CellIndex& min) {
    min_ = min;
    std::set<std::pair<int, int>> kept;
    for (const auto& c : occupied_) {
      if (contains({c.first, c.second})) kept.insert(c);
    }
    occupied_ = std::move(kept);
  }
  void integrate(const std::vector<ScanRay>& rays) {
    for (const ScanRay& ray : rays) {
      const Eigen::Vector2d end = ray.origin_world_m + ray.length_m * ray.direction_world;
      const CellIndex hit{static_cast<int>(std::floor(end.x() / resolution_m_)),
                          static_cast<int>(std::floor(end.y() / resolution_m_))};
      const double clear_until = ray.ends_on_return ? ray.length_m - 1.5 * resolution_m_ : ray.length_m;
      if (clear_until > 0.0) {
        traverse_cells(Eigen::Vector2d::Zero(), resolution_m_, ray.origin_world_m, ray.direction_world, clear_until,
                       [&](const CellIndex& c, double) {
                         if (!contains(c)) return false;
                         if (c != hit) occupied_.erase({c.x, c.y});
                         return true;
                       });
      }
      if (ray.ends_on_return && contains(hit)) occupied_.insert({hit.x, hit.y});
    }
  }
  bool occupied(const CellIndex& c) const { return occupied_.count({c.x, c.y}) != 0; }

 private:
  bool contains(const CellIndex& c) const {
    return c.x >= min_.x && c.y >= min_.y && c.x < min_.x + size_ && c.y < min_.y + size_;
  }

  int size_;
  double resolution_m_;
  CellIndex min_{0, 0};
  std::set<std::pair<int, int>> occupied_;
};

// Random scans from inside and outside a window that moves over negative and positive
// cells; windows of 40, 44 and 42 cells walk blocks of 8, 4 and 2.
TEST(LocalObstacleMap, ScansWalkingBlocksClearAndMarkWhatBeamsClearingEveryCellDo) {
  std::mt19937 rng(5);
  const double resolution = 0.05;
  for (const int size : {40, 44, 42}) {
    LocalObstacleMap map(size, resolution, InflationProfile{0.10, 0.20, 2.0, 6.0});
    CellByCellLocalMap reference(size, resolution);
    std::vector<CellIndex> changed, entered;
    CellIndex min{-size / 2, -size / 2};
    map.move_to(min, &changed, &entered);
    reference.move_to(min);
    std::uniform_real_distribution<double> unit(0.0, 1.0), angle(-M_PI, M_PI);
    for (int scan = 0; scan < 60; ++scan) {
      const double span_m = size * resolution;
      // Mostly from inside the window; one scan in ten from up to a window's width outside.
      const double reach = scan % 10 == 0 ? 3.0 : 1.0;
      const Eigen::Vector2d origin =
          resolution * Eigen::Vector2d(min.x, min.y) +
          span_m * Eigen::Vector2d(0.5 + reach * (unit(rng) - 0.5), 0.5 + reach * (unit(rng) - 0.5));
      std::vector<ScanRay> rays;
      for (int beam = 0; beam < 90; ++beam) {
        const double a = angle(rng);
        rays.push_back({origin, Eigen::Vector2d(std::cos(a), std::sin(a)), 0.1 + 1.5 * span_m * unit(rng),
                        unit(rng) < 0.8});
      }
      for (const ScanRay& ray : rays) map.integrate(ray, &changed);
      reference.integrate(rays);
      for (int y = min.y; y < min.y + size; ++y) {
        for (int x = min.x; x < min.x + size; ++x) {
          ASSERT_EQ(map.occupied({x, y}), reference.occupied({x, y}))
              << "window " << size << ", scan " << scan << ", cell " << x << "," << y;
        }
      }
      if (scan % 3 == 2) {
        std::uniform_int_distribution<int> step(-size / 3, size / 3);
        min = {min.x + step(rng), min.y + step(rng)};
        map.move_to(min, &changed, &entered);
        reference.move_to(min);
      }
    }
  }
}

}  // namespace
}  // namespace formation
