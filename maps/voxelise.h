// A world (maps/world.h) as a fully known occupancy map: the ground truth the planners run on.
//
// Voxel rule: voxel (or planning cell) k spans [k r, (k + 1) r) on each axis (OctoMap's key grid);
// it is known when its centre lies inside the world's bounds, and then occupied when it overlaps
// a solid (box, cylinder, ground) by more than 1e-6 m on every axis, free otherwise. So a box
// whose faces lie on voxel faces occupies exactly the voxels inside it, and a 0.3 m lamp post
// occupies every voxel it passes through, however coarse. Voxels outside the bounds are unknown.
#pragma once

#include <octomap/OcTree.h>

#include <memory>
#include <string>

#include "riskplan/core/voxel_grid.h"
#include "riskplan/maps/sensor_model.h"
#include "riskplan/maps/world.h"

namespace riskplan::maps {

struct VoxeliseOptions {
  double resolution_in_meters = 0.25;
  // Free voxels get clamping_min, occupied ones clamping_max; the tree carries this model.
  SensorModelOptions sensor = SensorModelOptions::GroundTruth();

  bool IsValid(std::string* error) const;
};

// Built top-down (maps/internal/octree_blocks.h): uniform free or solid blocks become single
// pruned leaves, so the cost follows the obstacles' surface, not the volume.
std::unique_ptr<octomap::OcTree> VoxeliseWorld(const World& world, const VoxeliseOptions& options,
                                               std::string* error);

// The planning grid of a world: cells of `resolution_in_meters` from the bounds' minimum snapped
// down to the resolution grid, far enough to cover the bounds.
GridGeometry WorldGrid(const World& world, double resolution_in_meters);

// The voxel rule per cell of `geometry` (any resolution and origin): known cells get
// options.sensor.clamping_max when occupied and clamping_min when free, as in VoxeliseWorld.
VoxelGrid VoxeliseWorldToGrid(const World& world, const GridGeometry& geometry,
                              const VoxeliseOptions& options);

}  // namespace riskplan::maps
