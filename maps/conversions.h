// Conversions between the dense grids of the planners (VoxelGrid: MovingAI maps through
// core/io/map_file.h, DenseRiskMap grids) and OctoMap trees.
#pragma once

#include <octomap/OcTree.h>

#include <memory>
#include <string>

#include "riskplan/core/voxel_grid.h"
#include "riskplan/maps/sensor_model.h"

namespace riskplan::maps {

// One voxel per grid cell: the tree's resolution is the grid's, and the grid's origin must lie on
// that voxel grid (origin / resolution integral). A known cell becomes a voxel with the log-odds
// of its occupancy clamped into [sensor.clamping_min, sensor.clamping_max]; unknown cells stay
// out of the tree. The tree carries `sensor`'s model. nullptr and a message on bad input.
std::unique_ptr<octomap::OcTree> OcTreeFromVoxelGrid(const VoxelGrid& grid,
                                                     const SensorModelOptions& sensor,
                                                     std::string* error);

// The planning-cell occupancies of `tree` over `geometry` by RiskOcTree's rule (max over the
// observed voxels a cell covers; unknown when none is). `geometry` must satisfy
// RiskOcTreeOptions::IsValid for the tree's resolution.
bool VoxelGridFromOcTree(const octomap::OcTree& tree, const GridGeometry& geometry, VoxelGrid* out,
                         std::string* error);

}  // namespace riskplan::maps
