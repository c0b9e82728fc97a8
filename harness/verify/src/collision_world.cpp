// The only translation unit of the harness that includes FCL.
#include "harness/verify/collision_world.h"

#include <cmath>
#include <limits>

#include <fcl/fcl.h>

#include "formation/common/angle.h"

namespace harness {
namespace {

constexpr double kFootprintHeight_m = 0.4;

fcl::Transform3d to_transform(const formation::Pose2& pose, double z_m) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = Eigen::AngleAxisd(pose.heading_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  tf.translation() = Eigen::Vector3d(pose.translation_m.x(), pose.translation_m.y(), z_m);
  return tf;
}

std::shared_ptr<fcl::Boxd> footprint_geometry(const OrientedBox& box) {
  return std::make_shared<fcl::Boxd>(box.length_m, box.width_m, kFootprintHeight_m);
}

// Closer than this counts as contact [m].
constexpr double kContact_m = 1e-4;

// The pose a linear motion from `begin` to `end` reaches at fraction t: translation and
// heading interpolated, the heading the short way round.
formation::Pose2 interpolate(const formation::Pose2& begin, const formation::Pose2& end, double t) {
  return {begin.translation_m + t * (end.translation_m - begin.translation_m),
          begin.heading_rad + t * formation::wrap_angle(end.heading_rad - begin.heading_rad)};
}

double box_distance(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  fcl::distance(&a, &b, request, result);
  return result.min_distance;  // FCL reports a negative value for overlapping boxes
}

// Conservative advancement: at fraction t the two are d apart, and no point of either
// can travel more than reach_m over the whole motion, so they cannot meet before
// t + d / reach_m. Stepping so never skips a contact, however thin the obstacle. FCL's
// own conservative-advancement solver was not used: a probe of FCL 0.7 found it missing
// a box that passes straight through another.
template <typename DistanceAt>
SweepContact conservative_advancement(const DistanceAt& distance_at, double reach_m) {
  double t = 0.0;
  for (int step = 0; step < 10000; ++step) {
    const double d = distance_at(t);
    if (d <= kContact_m) return {true, t};
    if (reach_m <= 0.0) return {};
    t += d / reach_m;
    if (t > 1.0) return {};
  }
  return {true, t};  // a motion grazing at under a tenth of a millimetre: call it contact
}

}  // namespace

std::vector<WallBox> merge_occupied_cells(const formation::OccupancyMap& map) {
  const formation::GridGeometry& g = map.geometry;
  struct Run {
    int x0, x1, y0, y1;  // cells [x0, x1) x [y0, y1)
  };
  std::vector<Run> open, done;
  for (int y = 0; y < g.height; ++y) {
    std::vector<Run> row;
    for (int x = 0; x < g.width;) {
      if (map.at({x, y}) != formation::CellOccupancy::kOccupied) {
        ++x;
        continue;
      }
      const int x0 = x;
      while (x < g.width && map.at({x, y}) == formation::CellOccupancy::kOccupied) ++x;
      row.push_back({x0, x, y, y + 1});
    }
    // A run with the same extent as an open box in the row below extends it.
    std::vector<Run> still_open;
    for (Run& r : row) {
      bool extended = false;
      for (Run& o : open) {
        if (o.x0 == r.x0 && o.x1 == r.x1 && o.y1 == y) {
          o.y1 = y + 1;
          still_open.push_back(o);
          o.y1 = -1;  // moved
          extended = true;
          break;
        }
      }
      if (!extended) still_open.push_back(r);
    }
    for (const Run& o : open) {
      if (o.y1 != -1) done.push_back(o);
    }
    open = std::move(still_open);
  }
  done.insert(done.end(), open.begin(), open.end());
  std::vector<WallBox> boxes;
  for (const Run& r : done) {
    boxes.push_back({g.origin_world_m + g.resolution_m * Eigen::Vector2d(r.x0, r.y0),
                     g.origin_world_m + g.resolution_m * Eigen::Vector2d(r.x1, r.y1)});
  }
  return boxes;
}

struct CollisionWorld::Impl {
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> walls;
  fcl::DynamicAABBTreeCollisionManagerd manager;
  double wall_height_m = 1.0;
};

CollisionWorld::CollisionWorld(const formation::OccupancyMap& map, double wall_height_m)
    : impl_(std::make_unique<Impl>()) {
  impl_->wall_height_m = wall_height_m;
  for (const WallBox& box : merge_occupied_cells(map)) {
    const Eigen::Vector2d size = box.max_world_m - box.min_world_m, centre = 0.5 * (box.min_world_m + box.max_world_m);
    auto geometry = std::make_shared<fcl::Boxd>(size.x(), size.y(), wall_height_m);
    impl_->walls.push_back(std::make_unique<fcl::CollisionObjectd>(
        geometry, to_transform(formation::Pose2{centre, 0.0}, 0.5 * wall_height_m)));
  }
  for (auto& wall : impl_->walls) impl_->manager.registerObject(wall.get());
  impl_->manager.setup();
}

CollisionWorld::~CollisionWorld() = default;

std::size_t CollisionWorld::wall_box_count() const { return impl_->walls.size(); }

double CollisionWorld::clearance_m(const OrientedBox& footprint) const {
  return clearance_m(footprint, std::numeric_limits<double>::max());
}

double CollisionWorld::clearance_m(const OrientedBox& footprint, double below_m) const {
  if (impl_->walls.empty()) return std::numeric_limits<double>::infinity();
  fcl::CollisionObjectd robot(footprint_geometry(footprint), to_transform(footprint.T_world_box, 0.5 * kFootprintHeight_m));
  // A distance result starts at its bound: the tree's walk skips the boxes whose AABBs are
  // farther, and the minimum over the rest is the minimum over all.
  fcl::DefaultDistanceData<double> data;
  data.result.min_distance = below_m;
  impl_->manager.distance(&robot, &data, fcl::DefaultDistanceFunction);
  // No wall below the bound: it was too low, and only a walk without one tells.
  const bool unbounded = below_m == std::numeric_limits<double>::max();
  if (!unbounded && !(data.result.min_distance < below_m)) return clearance_m(footprint);
  return std::max(0.0, data.result.min_distance);
}

SweepContact CollisionWorld::sweep(const OrientedBox& footprint, const formation::Pose2& end) const {
  if (impl_->walls.empty()) return {};
  // Candidate walls: those whose boxes meet the box that bounds the whole motion.
  const double reach = sweep_reach_m(footprint, end);
  const double half_diagonal = 0.5 * std::hypot(footprint.length_m, footprint.width_m);
  const Eigen::Vector2d low = footprint.T_world_box.translation_m.cwiseMin(end.translation_m) -
                              Eigen::Vector2d::Constant(half_diagonal + reach);
  const Eigen::Vector2d high = footprint.T_world_box.translation_m.cwiseMax(end.translation_m) +
                               Eigen::Vector2d::Constant(half_diagonal + reach);
  fcl::CollisionObjectd bound(std::make_shared<fcl::Boxd>(high.x() - low.x(), high.y() - low.y(), kFootprintHeight_m),
                              to_transform(formation::Pose2{0.5 * (low + high), 0.0}, 0.5 * kFootprintHeight_m));
  // The broad phase reports the walls whose bounding boxes meet the bound's: a cheap,
  // conservative filter; FCL's continuous check then runs on those alone.
  struct Candidates {
    const fcl::CollisionObjectd* query;
    std::vector<fcl::CollisionObjectd*> walls;
  } candidates{&bound, {}};
  impl_->manager.collide(&bound, &candidates, [](fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data) {
    auto* c = static_cast<Candidates*>(data);
    c->walls.push_back(o1 == c->query ? o2 : o1);
    return false;  // keep going: every candidate is wanted
  });
  const auto geometry = footprint_geometry(footprint);
  fcl::CollisionObjectd moving(geometry);
  SweepContact earliest;
  for (const fcl::CollisionObjectd* wall : candidates.walls) {
    const SweepContact contact = conservative_advancement(
        [&](double t) {
          moving.setTransform(to_transform(interpolate(footprint.T_world_box, end, t), 0.5 * kFootprintHeight_m));
          moving.computeAABB();
          return box_distance(moving, *wall);
        },
        reach);
    if (contact.collides && contact.time_of_contact < earliest.time_of_contact) earliest = contact;
  }
  return earliest;
}

double CollisionWorld::distance_between(const OrientedBox& a, const OrientedBox& b) {
  fcl::CollisionObjectd oa(footprint_geometry(a), to_transform(a.T_world_box, 0.5 * kFootprintHeight_m));
  fcl::CollisionObjectd ob(footprint_geometry(b), to_transform(b.T_world_box, 0.5 * kFootprintHeight_m));
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  fcl::distance(&oa, &ob, request, result);
  return std::max(0.0, result.min_distance);
}

SweepContact CollisionWorld::sweep_pair(const OrientedBox& a, const formation::Pose2& a_end, const OrientedBox& b,
                                        const formation::Pose2& b_end) {
  fcl::CollisionObjectd oa(footprint_geometry(a)), ob(footprint_geometry(b));
  return conservative_advancement(
      [&](double t) {
        oa.setTransform(to_transform(interpolate(a.T_world_box, a_end, t), 0.5 * kFootprintHeight_m));
        ob.setTransform(to_transform(interpolate(b.T_world_box, b_end, t), 0.5 * kFootprintHeight_m));
        oa.computeAABB();
        ob.computeAABB();
        return box_distance(oa, ob);
      },
      sweep_reach_m(a, a_end) + sweep_reach_m(b, b_end));
}

double sweep_reach_m(const OrientedBox& footprint, const formation::Pose2& end) {
  const double turn = std::abs(formation::wrap_angle(end.heading_rad - footprint.T_world_box.heading_rad));
  return (end.translation_m - footprint.T_world_box.translation_m).norm() +
         turn * 0.5 * std::hypot(footprint.length_m, footprint.width_m);
}

}  // namespace harness
