// The OctoMap sensor model (Hornung et al. 2013, eq. 2-4): log-odds increments for a hit and a
// miss, clamping thresholds, and the occupancy threshold. All values are probabilities in (0, 1).
#pragma once

#include <string>

namespace octomap {
class OcTree;
}

namespace riskplan::maps {

struct SensorModelOptions {
  double probability_hit = 0.7;
  double probability_miss = 0.4;
  // Occupancy is clamped to [clamping_min, clamping_max] after every update (and by
  // OcTree::setNodeValue). These are also the values a .bt file's free / occupied leaves take
  // when read, since .bt stores one bit per leaf.
  double clamping_min = 0.1192;
  double clamping_max = 0.971;
  // A voxel is "occupied" (OcTree::isNodeOccupied, statistics) at or above this.
  double occupancy_threshold = 0.5;

  // OctoMap's own defaults (the values above).
  static SensorModelOptions OctoMapDefault();
  // PX4-Avoidance global_planner: hit 0.9, miss 0.45, clamping 0.01-0.99 (design.md section 3).
  static SensorModelOptions Reference();
  // For maps made from ground truth (worlds, MovingAI maps, dense grids): free 0.001, occupied
  // 0.999, so a known free cell carries (almost) no risk.
  static SensorModelOptions GroundTruth();
  // "octomap", "reference", "ground-truth".
  static bool FromPresetName(const std::string& name, SensorModelOptions* out, std::string* error);

  bool IsValid(std::string* error) const;
  void ApplyTo(octomap::OcTree* tree) const;
};

}  // namespace riskplan::maps
