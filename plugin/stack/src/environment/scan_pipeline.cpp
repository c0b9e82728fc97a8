#include "formation/environment/scan_pipeline.h"

namespace formation {

ScanPipeline::ScanPipeline(const ScanPipelineOptions& options)
    : options_(options), outlier_filter_(options.outlier_filter) {}

void ScanPipeline::process(const LaserScan& scan, ProcessedScan* out) {
  extract_scan_points(scan, options_.security_distance_m, &in_zone_);
  outlier_filter_.filter(in_zone_.points_robot_m, &kept_indices_);

  ScanPoints& kept = out->kept;
  kept.clear();
  kept.invalid_readings = in_zone_.invalid_readings;
  kept.beyond_security_distance = in_zone_.beyond_security_distance;
  for (const std::size_t k : kept_indices_) {
    kept.points_robot_m.push_back(in_zone_.points_robot_m[k]);
    kept.beam_indices.push_back(in_zone_.beam_indices[k]);
  }
  out->outliers_removed = in_zone_.points_robot_m.size() - kept_indices_.size();
  out->segments_robot = split_and_merge(kept.points_robot_m, options_.segmentation);
}

}  // namespace formation
