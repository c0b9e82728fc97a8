#include "formation/robot/footprint.h"

namespace formation {

void append_footprint_outline(const Pose2& T_frame_footprint, const Footprint& footprint, double spacing_m,
                              std::vector<Eigen::Vector2d>* points_m) {
  const double hl = 0.5 * footprint.length_m, hw = 0.5 * footprint.width_m;
  const RigidTransform2 frame_footprint = T_frame_footprint.rigid_transform();
  const Eigen::Vector2d corners[4] = {{hl, hw}, {-hl, hw}, {-hl, -hw}, {hl, -hw}};
  for (int c = 0; c < 4; ++c) {
    const Eigen::Vector2d& a = corners[c];
    const Eigen::Vector2d& b = corners[(c + 1) % 4];
    const int steps = static_cast<int>(std::ceil((b - a).norm() / spacing_m));
    for (int i = 0; i < steps; ++i) {
      points_m->push_back(frame_footprint.transform_point(a + (b - a) * (static_cast<double>(i) / steps)));
    }
  }
}

}  // namespace formation
