// What the planner-only thesis experiments (`altitude`, `heuristics`, `bidirectional`) share: the
// cost and risk model of the simulator's `prior` strategy as experiment parameters, ground-truth
// planning grids of worlds, parameter lists, and the statistics of their summaries.
//
// The model defaults are sim/strategy.h's `prior` strategy (the reference implementation's
// effective defaults, design.md section 3): c_h 1, c_u 5, c_d 1, lambda 500, p_n 0.1 over the
// 6-neighbourhood with the ground occupied, risk ceiling 0.2, the reference height prior, 1 m
// cells, no turn costs (the cell graph, the thesis's "search3D").
#pragma once

#include <string>
#include <vector>

#include "riskplan/core/voxel_grid.h"
#include "riskplan/framework/experiment.h"
#include "riskplan/maps/world.h"
#include "riskplan/planners/cost_model.h"
#include "riskplan/planners/planner.h"
#include "riskplan/planners/risk_model.h"

namespace riskplan::experiments {

// lambda, up-cost, down-cost, p-n, max-cell-risk, prior, cell-size.
std::vector<ParameterSpec> ModelParameterSpecs();

// The `decay` height prior: 1 below 1 m (the ground metre, as in the reference table), then
//   p(z) = 0.2 exp(-(z - 1 m) / 2.9 m),
// the exponential that fits the reference table (design.md section 3) from 1 to 9 m within
// 15 % (0.2, 0.14 / 0.133, 0.100 / 0.1, 0.071 / 0.083, 0.050 / 0.05, ... 0.0127 / 0.0125 at 9 m),
// continued upwards without the table's 0.001 floor at 10 m, so the prior keeps decreasing with
// height. Bands of 0.1 m up to 100 m, each with the value at its middle; above, the last band.
HeightPrior DecayingHeightPrior();

struct PlanningModel {
  CostModelOptions cost;
  RiskModelOptions risk;
  double cell_size_in_meters = 1.0;
  std::string Describe() const;  // one line for summaries
};
// Reads the parameters of ModelParameterSpecs(); throws ExperimentError naming the parameter.
PlanningModel ModelFromContext(const ExperimentContext& ctx);

// "1,2,4" -> {1, 2, 4}; throws ExperimentError naming `parameter` on bad text or an empty list.
std::vector<double> ParseDoubleList(const std::string& parameter, const std::string& text);

// A built-in world or world file; throws ExperimentError with the loader's message.
maps::World LoadWorldOrThrow(const std::string& name_or_path);
// The world's planning grid at `cell` metres, cut to the layers below `max_altitude_in_meters`,
// every cell known (the ground-truth voxel rule of maps/voxelise.h).
VoxelGrid GroundTruthGrid(const maps::World& world, double cell_in_meters,
                          double max_altitude_in_meters);
// Marks every cell whose centre is farther than `radius_in_meters` (horizontally and vertically)
// from `centre` unknown. A negative radius keeps everything known.
void ForgetBeyond(VoxelGrid* grid, const Cell& centre, double radius_in_meters);

// The cell of a search vertex of the cell or pose graph (the pose graph packs cell x heading).
Cell VertexCell(GraphKind graph, const GridGeometry& geometry, VertexId v);

// Top-view pictures of searches (table "picture"): columns config, kind, x_m, y_m, z_m, count.
// kind "obstacle": per map column the top of the highest known occupied cell (z_m), count 1;
// "expanded": per column the number of expanded vertices (count) and the highest one (z_m);
// "path": the path's cells in order (count = index). Coordinates are cell centres.
std::vector<Column> PictureColumns();
void AddPictureObstacles(Table& table, int run, const VoxelGrid& grid);
void AddPictureExpanded(Table& table, int run, const std::string& config, GraphKind graph,
                        const GridGeometry& geometry, const std::vector<VertexId>& expanded);
void AddPicturePath(Table& table, int run, const std::string& config, const GridGeometry& geometry,
                    const std::vector<Cell>& path);

// A parameter as recorded in the result files, or `fallback`.
std::string RecordedParameter(const SummaryInput& input, const std::string& name,
                              const std::string& fallback);

// Geometric mean and its 95 % interval (MeanInterval on the logarithms); values must be > 0.
Interval GeometricMeanInterval(const std::vector<double>& values);

// "%.3g".
std::string Short(double value);

}  // namespace riskplan::experiments
