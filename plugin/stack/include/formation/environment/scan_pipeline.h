#pragma once

#include <vector>

#include "formation/common/laser_scan.h"
#include "formation/environment/line_segment.h"
#include "formation/environment/outlier_filter.h"
#include "formation/environment/scan_points.h"
#include "formation/environment/split_and_merge.h"

namespace formation {

struct ScanPipelineOptions {
  /// Returns farther than this from the robot centre are ignored (paper, IV-A.1) [m], > 0.
  double security_distance_m = 1.5;
  OutlierFilterOptions outlier_filter;
  SplitAndMergeOptions segmentation;
};

/// What one scan became after the pipeline.
struct ProcessedScan {
  /// Returns inside the security zone that survived the outlier filter, robot frame.
  ScanPoints kept;
  /// How many returns inside the security zone the outlier filter removed.
  std::size_t outliers_removed = 0;
  /// Segments fitted to the kept points, robot frame, scan order.
  std::vector<LineSegment> segments_robot;

  void clear() {
    kept.clear();
    outliers_removed = 0;
    segments_robot.clear();
  }
};

/// The laser path of one control cycle: valid returns inside the security distance, PCL
/// outlier filter, split-and-merge. The same object serves the harness and the Player
/// driver, so both see a scan the same way.
class ScanPipeline {
 public:
  explicit ScanPipeline(const ScanPipelineOptions& options);

  /// Processes `scan` into `out` (overwritten, storage reused).
  void process(const LaserScan& scan, ProcessedScan* out);

  const ScanPipelineOptions& options() const { return options_; }

 private:
  ScanPipelineOptions options_;
  OutlierFilter outlier_filter_;
  ScanPoints in_zone_;
  std::vector<std::size_t> kept_indices_;
};

}  // namespace formation
