// Every map input a planning query accepts, as one occupancy grid of planning cells:
//   - a planners map file: MovingAI .map / .3dmap or riskplan .voxmap (core/io/map_file.h);
//     one planning cell per map cell, in the file's own frame (cell size 1 m for MovingAI);
//   - an OctoMap file, .bt or .ot (maps/octree_io.h), for example from octomap_server or a
//     flight's map.bt: cells of `cell_size_in_meters` (default: the tree's resolution), each
//     holding RiskOcTree's rule (the maximum over the observed voxels it covers, unknown when none
//     is). The grid covers the tree's known voxels and every point of `include_points`;
//   - a world: a built-in name ("default", "two-houses") or a YAML world file (maps/world_file.h),
//     voxelised as ground truth (maps/voxelise.h) at `cell_size_in_meters` (default 1 m).
// OctoMap files are recognised by their first line, not their name; a name that is not a file is
// looked up among the built-in worlds.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "riskplan/core/enum_names.h"
#include "riskplan/core/types.h"
#include "riskplan/core/voxel_grid.h"
#include "riskplan/maps/sensor_model.h"

namespace riskplan::maps {

enum class PlanningInputKind { kMapFile, kOcTree, kWorld };

}  // namespace riskplan::maps

template <>
struct riskplan::EnumNames<riskplan::maps::PlanningInputKind> {
  using Kind = riskplan::maps::PlanningInputKind;
  static constexpr std::array<std::pair<Kind, std::string_view>, 3> kNames{
      {{Kind::kMapFile, "map-file"}, {Kind::kOcTree, "octomap"}, {Kind::kWorld, "world"}}};
};

namespace riskplan::maps {

struct PlanningInputOptions {
  // Edge of a planning cell in metres. 0: the input's own (the tree's resolution, 1 m for a
  // world). Must be 0 for map files, whose cells are the planning cells; for an OctoMap it must be
  // an integer multiple of the tree's resolution.
  double cell_size_in_meters = 0.0;
  // The occupancy that an OctoMap's .bt leaves (free / occupied) and a world's cells take.
  SensorModelOptions sensor = SensorModelOptions::GroundTruth();
  // Points in metres that an OctoMap's grid must also cover (a start and goal outside the
  // observed space); cells there are unknown.
  std::vector<Point3> include_points;

  bool IsValid(std::string* error) const;
};

struct PlanningInput {
  VoxelGrid grid;
  PlanningInputKind kind = PlanningInputKind::kMapFile;
  // What was loaded, for reports: "movingai-2d", "octomap .bt, 0.25 m voxels", "world default".
  std::string description;
};

// Loads `name` (a path or a built-in world's name). False and a message naming the file (and
// line), the world or the option on failure.
bool LoadPlanningInput(const std::string& name, const PlanningInputOptions& options,
                       PlanningInput* out, std::string* error);

}  // namespace riskplan::maps
