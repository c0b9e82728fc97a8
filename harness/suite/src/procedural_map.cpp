#include "harness/suite/procedural_map.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace harness {
namespace {

constexpr double kResolution_m = 0.05;
constexpr double kWall_m = 0.15;

// A map being drawn: occupied cells as 1, row 0 at the bottom (world y up).
class Canvas {
 public:
  Canvas(double width_m, double height_m, bool occupied)
      : width_(static_cast<int>(std::ceil(width_m / kResolution_m))),
        height_(static_cast<int>(std::ceil(height_m / kResolution_m))),
        cells_(static_cast<std::size_t>(width_) * height_, occupied ? 1 : 0) {}

  int width() const { return width_; }
  int height() const { return height_; }
  double width_m() const { return width_ * kResolution_m; }
  double height_m() const { return height_ * kResolution_m; }
  bool occupied(int x, int y) const { return x < 0 || y < 0 || x >= width_ || y >= height_ || cells_[index(x, y)]; }
  Eigen::Vector2d centre(int x, int y) const { return kResolution_m * Eigen::Vector2d(x + 0.5, y + 0.5); }
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width_ + x; }

  // Sets every cell whose centre lies in [x0, x1] x [y0, y1] [m].
  void rect(double x0, double y0, double x1, double y1, bool occupied) {
    for_cells(std::min(x0, x1), std::min(y0, y1), std::max(x0, x1), std::max(y0, y1),
              [&](int x, int y, const Eigen::Vector2d&) { cells_[index(x, y)] = occupied; });
  }
  // Sets every cell whose centre lies within `radius_m` of the segment a-b [m].
  void capsule(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double radius_m, bool occupied) {
    const Eigen::Vector2d lo = a.cwiseMin(b).array() - radius_m, hi = a.cwiseMax(b).array() + radius_m;
    const Eigen::Vector2d d = b - a;
    const double length_sq = d.squaredNorm();
    for_cells(lo.x(), lo.y(), hi.x(), hi.y(), [&](int x, int y, const Eigen::Vector2d& p) {
      const double t = length_sq > 0.0 ? std::clamp((p - a).dot(d) / length_sq, 0.0, 1.0) : 0.0;
      if ((p - (a + t * d)).norm() <= radius_m) cells_[index(x, y)] = occupied;
    });
  }
  // A wall round the border.
  void border() {
    rect(0.0, 0.0, width_m(), kWall_m, true);
    rect(0.0, height_m() - kWall_m, width_m(), height_m(), true);
    rect(0.0, 0.0, kWall_m, height_m(), true);
    rect(width_m() - kWall_m, 0.0, width_m(), height_m(), true);
  }

  // Distance from each cell's centre to the nearest occupied cell's centre [m] (two-pass
  // chamfer with 1 and sqrt 2 steps: within 8 % of the Euclidean distance).
  std::vector<double> clearance_m() const {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    std::vector<double> d(cells_.size(), kInf);
    for (std::size_t i = 0; i < cells_.size(); ++i) d[i] = cells_[i] ? 0.0 : kInf;
    const double s = kResolution_m, diagonal = std::sqrt(2.0) * kResolution_m;
    const auto relax = [&](int x, int y, int dx, int dy, double step) {
      const int nx = x + dx, ny = y + dy;
      const double from = (nx < 0 || ny < 0 || nx >= width_ || ny >= height_) ? 0.0 : d[index(nx, ny)];
      d[index(x, y)] = std::min(d[index(x, y)], from + step);
    };
    for (int y = 0; y < height_; ++y) {
      for (int x = 0; x < width_; ++x) {
        relax(x, y, -1, 0, s);
        relax(x, y, 0, -1, s);
        relax(x, y, -1, -1, diagonal);
        relax(x, y, 1, -1, diagonal);
      }
    }
    for (int y = height_ - 1; y >= 0; --y) {
      for (int x = width_ - 1; x >= 0; --x) {
        relax(x, y, 1, 0, s);
        relax(x, y, 0, 1, s);
        relax(x, y, 1, 1, diagonal);
        relax(x, y, -1, 1, diagonal);
      }
    }
    return d;
  }

  formation::OccupancyMap to_map(const std::string& source) const {
    formation::OccupancyMap map;
    map.source = source;
    map.geometry.origin_world_m = Eigen::Vector2d::Zero();
    map.geometry.resolution_m = kResolution_m;
    map.geometry.width = width_;
    map.geometry.height = height_;
    map.cells.resize(cells_.size());
    for (std::size_t i = 0; i < cells_.size(); ++i) {
      map.cells[i] = cells_[i] ? formation::CellOccupancy::kOccupied : formation::CellOccupancy::kFree;
    }
    return map;
  }

 private:
  template <typename F>
  void for_cells(double x0, double y0, double x1, double y1, const F& f) {
    const int cx0 = std::max(0, static_cast<int>(std::floor(x0 / kResolution_m)));
    const int cy0 = std::max(0, static_cast<int>(std::floor(y0 / kResolution_m)));
    const int cx1 = std::min(width_ - 1, static_cast<int>(std::ceil(x1 / kResolution_m)));
    const int cy1 = std::min(height_ - 1, static_cast<int>(std::ceil(y1 / kResolution_m)));
    for (int y = cy0; y <= cy1; ++y) {
      for (int x = cx0; x <= cx1; ++x) {
        const Eigen::Vector2d p = centre(x, y);
        if (p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1) f(x, y, p);
      }
    }
  }

  int width_, height_;
  std::vector<std::uint8_t> cells_;
};

double uniform(double low, double high, std::mt19937_64* g) { return std::uniform_real_distribution<double>(low, high)(*g); }
int uniform_int(int low, int high, std::mt19937_64* g) { return std::uniform_int_distribution<int>(low, high)(*g); }

std::string metres(double v) {
  std::ostringstream out;
  out.precision(2);
  out << std::fixed << v;
  return out.str();
}

// Cellular-automaton caves on 0.4 m blocks: 40 % filled at random, then five rounds in which
// a block becomes rock with five or more rock neighbours of eight.
Canvas draw_cave(std::mt19937_64* g, std::string* description) {
  const double size_m = uniform(24.0, 32.0, g);
  constexpr double kBlock_m = 0.4;
  const int n = static_cast<int>(size_m / kBlock_m);
  std::vector<int> rock(static_cast<std::size_t>(n) * n);
  for (int& r : rock) r = uniform(0.0, 1.0, g) < 0.40;
  const auto at = [&](const std::vector<int>& v, int x, int y) {
    return x < 0 || y < 0 || x >= n || y >= n ? 1 : v[static_cast<std::size_t>(y) * n + x];
  };
  for (int round = 0; round < 5; ++round) {
    std::vector<int> next(rock.size());
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        int neighbours = 0;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) neighbours += (dx || dy) ? at(rock, x + dx, y + dy) : 0;
        }
        next[static_cast<std::size_t>(y) * n + x] = neighbours >= 5 || (neighbours >= 4 && at(rock, x, y));
      }
    }
    rock = std::move(next);
  }
  Canvas canvas(n * kBlock_m, n * kBlock_m, false);
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      if (at(rock, x, y)) canvas.rect(x * kBlock_m, y * kBlock_m, (x + 1) * kBlock_m, (y + 1) * kBlock_m, true);
    }
  }
  canvas.border();
  *description = "cave " + metres(canvas.width_m()) + " m";
  return canvas;
}

// Rooms along both sides of a hallway; each room has a door onto it, and neighbours a door
// between them half the time.
Canvas draw_office(std::mt19937_64* g, std::string* description) {
  const int rooms_per_side = uniform_int(3, 5, g);
  const double room_w = uniform(4.0, 6.0, g), room_d = uniform(4.0, 6.0, g), hall_w = uniform(1.8, 2.6, g);
  const double width = rooms_per_side * room_w + 2.0 * kWall_m, height = 2.0 * room_d + hall_w + 2.0 * kWall_m;
  Canvas canvas(width, height, false);
  canvas.border();
  const double hall_lo = kWall_m + room_d, hall_hi = hall_lo + hall_w;
  double narrowest = std::numeric_limits<double>::infinity();
  const auto door_width = [&] {
    const double w = uniform(0.8, 1.5, g);
    narrowest = std::min(narrowest, w);
    return w;
  };
  // The walls between the rooms and the hallway, each with a door.
  for (const double y : {hall_lo, hall_hi}) {
    canvas.rect(0.0, y - 0.5 * kWall_m, width, y + 0.5 * kWall_m, true);
    for (int r = 0; r < rooms_per_side; ++r) {
      const double x0 = kWall_m + r * room_w, w = door_width();
      const double at = uniform(x0 + 0.4, x0 + room_w - 0.4 - w, g);
      canvas.rect(at, y - kWall_m, at + w, y + kWall_m, false);
    }
  }
  // The walls between neighbouring rooms, a door in half of them.
  for (int r = 1; r < rooms_per_side; ++r) {
    const double x = kWall_m + r * room_w;
    for (const auto& [y0, y1] : {std::pair{0.0, hall_lo}, std::pair{hall_hi, height}}) {
      canvas.rect(x - 0.5 * kWall_m, y0, x + 0.5 * kWall_m, y1, true);
      if (uniform(0.0, 1.0, g) < 0.5) {
        const double w = door_width();
        const double at = uniform(y0 + 0.5, y1 - 0.5 - w, g);
        canvas.rect(x - kWall_m, at, x + kWall_m, at + w, false);
      }
    }
  }
  *description = "office " + std::to_string(2 * rooms_per_side) + " rooms, narrowest door " + metres(narrowest) + " m";
  return canvas;
}

// A corridor of four to six legs, each turning by +-90 or +-135 degrees from the last.
Canvas draw_corridors(std::mt19937_64* g, std::string* description, std::vector<Eigen::Vector2d>* legs) {
  const double width = uniform(1.6, 3.5, g);
  const int count = uniform_int(4, 6, g);
  std::vector<Eigen::Vector2d> points{Eigen::Vector2d::Zero()};
  double heading = 0.0;
  for (int k = 0; k < count; ++k) {
    if (k > 0) {
      const double turn = uniform(0.0, 1.0, g) < 0.5 ? M_PI / 2.0 : 3.0 * M_PI / 4.0;
      heading += uniform(0.0, 1.0, g) < 0.5 ? turn : -turn;
    }
    const double length = uniform(5.0, 9.0, g);
    points.push_back(points.back() + length * Eigen::Vector2d(std::cos(heading), std::sin(heading)));
  }
  Eigen::Vector2d lo = points.front(), hi = points.front();
  for (const Eigen::Vector2d& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double margin = 0.5 * width + 1.0;
  for (Eigen::Vector2d& p : points) p += Eigen::Vector2d::Constant(margin) - lo;
  Canvas canvas(hi.x() - lo.x() + 2.0 * margin, hi.y() - lo.y() + 2.0 * margin, true);
  for (std::size_t k = 1; k < points.size(); ++k) canvas.capsule(points[k - 1], points[k], 0.5 * width, false);
  *legs = points;
  *description = "corridors " + metres(width) + " m wide, " + std::to_string(count) + " legs";
  return canvas;
}

// A walled field with 15 to 40 boxes and posts.
Canvas draw_open_ground(std::mt19937_64* g, std::string* description) {
  const double size = uniform(24.0, 32.0, g);
  Canvas canvas(size, size, false);
  canvas.border();
  const int count = uniform_int(15, 40, g);
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector2d c(uniform(1.0, size - 1.0, g), uniform(1.0, size - 1.0, g));
    if (uniform(0.0, 1.0, g) < 0.5) {
      const double a = uniform(0.3, 1.5, g), b = uniform(0.3, 1.5, g);
      canvas.rect(c.x() - 0.5 * a, c.y() - 0.5 * b, c.x() + 0.5 * a, c.y() + 0.5 * b, true);
    } else {
      canvas.capsule(c, c, uniform(0.15, 0.5, g), true);
    }
  }
  *description = "open ground " + metres(size) + " m, " + std::to_string(count) + " obstacles";
  return canvas;
}

// The cells a disc of `radius_m` reaches from `from` (indices of the canvas), by 8-neighbour
// flood fill over cells at least that far from every wall.
std::vector<std::uint8_t> reachable(const Canvas& canvas, const std::vector<double>& clearance, double radius_m,
                                    std::size_t from) {
  std::vector<std::uint8_t> seen(clearance.size(), 0);
  if (clearance[from] < radius_m) return seen;
  std::deque<std::size_t> frontier{from};
  seen[from] = 1;
  while (!frontier.empty()) {
    const std::size_t i = frontier.front();
    frontier.pop_front();
    const int x = static_cast<int>(i % canvas.width()), y = static_cast<int>(i / canvas.width());
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= canvas.width() || ny >= canvas.height()) continue;
        const std::size_t j = canvas.index(nx, ny);
        if (!seen[j] && clearance[j] >= radius_m) {
          seen[j] = 1;
          frontier.push_back(j);
        }
      }
    }
  }
  return seen;
}

}  // namespace

const char* to_string(MapKind kind) {
  switch (kind) {
    case MapKind::kCave: return "cave";
    case MapKind::kOffice: return "office";
    case MapKind::kCorridors: return "corridors";
    case MapKind::kOpenGround: return "open_ground";
  }
  return "unknown";
}

ProceduralMap draw_map(MapKind kind, double passage_radius_m, double min_separation_m, const StartFits& fits,
                       std::mt19937_64* generator) {
  ProceduralMap result;
  result.kind = kind;
  std::vector<Eigen::Vector2d> legs;
  const Canvas canvas = kind == MapKind::kCave        ? draw_cave(generator, &result.description)
                        : kind == MapKind::kOffice    ? draw_office(generator, &result.description)
                        : kind == MapKind::kCorridors ? draw_corridors(generator, &result.description, &legs)
                                                      : draw_open_ground(generator, &result.description);
  result.map = canvas.to_map(std::string("<suite ") + to_string(kind) + " map>");
  const std::vector<double> clearance = canvas.clearance_m();
  const auto cell_of = [&](const Eigen::Vector2d& p) {
    return canvas.index(std::clamp(static_cast<int>(p.x() / kResolution_m), 0, canvas.width() - 1),
                        std::clamp(static_cast<int>(p.y() / kResolution_m), 0, canvas.height() - 1));
  };
  const auto centre_of = [&](std::size_t i) {
    return canvas.centre(static_cast<int>(i % canvas.width()), static_cast<int>(i / canvas.width()));
  };
  if (kind == MapKind::kCorridors) {
    // Along the first leg, facing along it, to the far end of the corridor.
    const Eigen::Vector2d along = (legs[1] - legs[0]).normalized();
    const double first_leg_m = (legs[1] - legs[0]).norm();
    result.start_heading_rad = std::atan2(along.y(), along.x());
    result.goal_world_m = legs.back() - 0.5 * (legs.back() - legs[legs.size() - 2]).normalized();
    for (int k = 0; k < 30; ++k) {
      const Eigen::Vector2d start = legs.front() + (0.5 + (first_leg_m - 1.0) * k / 30.0) * along;
      if (!fits(result.map, start, result.start_heading_rad)) continue;
      const std::vector<std::uint8_t> seen = reachable(canvas, clearance, passage_radius_m, cell_of(start));
      if (!seen[cell_of(result.goal_world_m)] || (result.goal_world_m - start).norm() < min_separation_m) break;
      result.start_world_m = start;
      return result;
    }
    throw std::runtime_error("no start fits the corridor, or its ends are not joined");
  }
  // Elsewhere: a start with room that fits, then the goal farthest from it among 400 drawn,
  // within the part of the free ground a disc of passage_radius_m reaches.
  std::vector<std::size_t> roomy;
  for (std::size_t i = 0; i < clearance.size(); ++i) {
    if (clearance[i] >= 2.0 * passage_radius_m) roomy.push_back(i);
  }
  if (roomy.empty()) throw std::runtime_error("no room on the map");
  const auto draw_roomy = [&] { return roomy[std::uniform_int_distribution<std::size_t>(0, roomy.size() - 1)(*generator)]; };
  for (int attempt = 0; attempt < 30; ++attempt) {
    const std::size_t start = draw_roomy();
    const std::vector<std::uint8_t> seen = reachable(canvas, clearance, passage_radius_m, start);
    std::optional<std::size_t> goal;
    double best_m = min_separation_m;
    for (int k = 0; k < 400; ++k) {
      const std::size_t i = draw_roomy();
      const double d = (centre_of(i) - centre_of(start)).norm();
      if (seen[i] && d >= best_m) {
        best_m = d;
        goal = i;
      }
    }
    if (!goal) continue;
    const Eigen::Vector2d towards = centre_of(*goal) - centre_of(start);
    const double heading_rad = std::atan2(towards.y(), towards.x());
    if (!fits(result.map, centre_of(start), heading_rad)) continue;
    result.start_world_m = centre_of(start);
    result.goal_world_m = centre_of(*goal);
    result.start_heading_rad = heading_rad;
    return result;
  }
  throw std::runtime_error("no start fits with a goal far enough from it");
}

}  // namespace harness
