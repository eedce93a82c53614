// Loaders for the MovingAI pathfinding benchmarks (Sturtevant 2012, "Benchmarks for Grid-Based
// Pathfinding"; Brewer & Sturtevant 2018, "Benchmarks for Pathfinding in 3D Voxel Space").
//
// Maps become a VoxelGrid with resolution 1 m and origin (0, 0, 0) in which every cell is known:
// passable cells have occupancy 0, blocked cells occupancy 1. With CostModelOptions::Distance()
// (max_cell_risk 0.5) the graphs then see exactly the benchmark's free space.
//
// * 2-D `.map`:  "type octile", "height H", "width W" (either order), "map", then H rows of W
//   characters. Map row r is y = r, column c is x = c, and the grid has one layer (z = 0).
//   Passable: '.' and 'G'. Blocked: '@', 'O', 'T', 'S', 'W' (out of bounds, trees, swamp,
//   water; tests/data/movingai/SOURCE.md: only '.' and 'G' are passable). Any other character
//   is an error, so a corrupted file is not silently read as walls.
// * 3-D `.3dmap`: "voxel X Y Z", then one blocked voxel "x y z" per line, 0 <= x < X etc.
//   Everything not listed is free.
// * 2-D `.map.scen`: "version 1" (or "version 1.0"), then one scenario per line, tab-separated:
//   bucket, map, width, height, start x, start y, goal x, goal y, optimal length.
// * 3-D `.3dmap.3dscen`: "version 1", a line naming the map, then "sx sy sz gx gy gz cost ratio"
//   per line (ratio = optimal cost / heuristic estimate).
//
// Every error names the file and line: "path:line: what is wrong". Blank lines are skipped in
// scenario files and after the map; inside a 2-D map's rows they are an error (a short row).
#pragma once

#include <string>
#include <vector>

#include "riskplan/core/types.h"
#include "riskplan/core/voxel_grid.h"

namespace riskplan {

// 2-D octile map -> VoxelGrid(W, H, 1).
bool LoadMovingAiMap(const std::string& path, VoxelGrid* out, std::string* error);
// 3-D voxel map -> VoxelGrid(X, Y, Z). X * Y * Z must fit a VertexId (2^31 - 1 cells).
bool LoadMovingAi3DMap(const std::string& path, VoxelGrid* out, std::string* error);

struct MovingAiScenario {
  int line = 0;        // 1-based line of the scenario file
  int bucket = 0;      // 2-D only
  int map_width = 0;   // 2-D only: the map size the scenario was made for
  int map_height = 0;  // 2-D only
  Cell start;
  Cell goal;
  double optimal = 0.0;  // the published optimal cost
  double ratio = 0.0;    // 3-D only: optimal / heuristic
  // How far the exact optimum can be from `optimal`: half a unit of the last digit the file's
  // number format can have printed, plus, in 2-D files, the generator's float sqrt(2) error
  // (see LoadMovingAiScenarios).
  double optimal_tolerance = 0.0;
};

struct MovingAiScenarioFile {
  int dimensions = 2;    // 2 for .map.scen, 3 for .3dmap.3dscen
  std::string map_name;  // 3-D: the header's map line; 2-D: the first scenario's map column
  // In file order: scenarios[i] is the i-th scenario line (index i in the CLI's CSV).
  std::vector<MovingAiScenario> scenarios;
};

// Loads a 2-D or 3-D scenario file, told apart by its second line (one field: a 3-D map name;
// nine tab-separated fields: a 2-D scenario). A file with a header and no scenario is valid.
//
// The optimal costs are printed with a fixed number of significant digits in 2-D files (%g, 6
// digits: "4.41421", "3894.93", "6") and a fixed number of decimals in 3-D files ("%.8f"). The
// loader recognises the format (all values with the same number of decimals -> fixed; otherwise
// significant digits, the most printed by any line) and sets optimal_tolerance to half a unit of
// the last digit of that format: 0.5e-8 for "%.8f", 0.5 * 10^(floor(log10 v) - 5) for "%g".
// The 2-D generator also priced a diagonal move as sqrt(2) rounded to a float (1.41421354, 2.42e-8
// low): every shipped 2-D scenario equals "%.6g" of straight + diagonal * float(sqrt 2), so a
// long path is published up to 1.7e-8 * optimal below its exact cost, which the tolerance adds.
// The 3-D files match the exact (double) costs to their 8 decimals.
bool LoadMovingAiScenarios(const std::string& path, MovingAiScenarioFile* out, std::string* error);

// Checks that every scenario fits `geometry`: start and goal inside it and, for 2-D files, the
// width and height columns equal to the map's. Errors name the scenario file's line.
bool CheckScenariosFitMap(const MovingAiScenarioFile& scenarios, const std::string& scen_path,
                          const GridGeometry& geometry, std::string* error);

}  // namespace riskplan
