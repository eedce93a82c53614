// NavigationWorld and the options of the 3-D navigation benchmark (navigation/navigation_3d.h):
// the collision scene, the planning grid and the checks of a start or goal; the agent's
// run itself is in navigation_3d.cc.
#include <cmath>
#include <sstream>

#include "riskplan/core/types.h"
#include "riskplan/maps/voxelise.h"
#include "riskplan/navigation/navigation_3d.h"
#include "riskplan/planners/best_first_search.h"
#include "riskplan/planners/cell_graph_3d.h"
#include "riskplan/sim/random.h"
#include "riskplan/sim/world_adapter.h"

namespace riskplan::experiments {

bool Navigation3DOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& s) {
    if (error) *error = s;
    return false;
  };
  if (planners.empty()) return fail("planners is empty: choose at least one");
  for (PlannerKind p : planners) {
    if (!Offers(p, PlannerUse::kReplan)) {
      return fail("planners: '" + std::string(TraitsOf(p).name) +
                  "' does not replan (valid: " + PlannerNames(PlannerUse::kReplan) + ")");
    }
  }
  auto bad_res = [](double r) { return !std::isfinite(r) || r <= 0.0; };
  if (bad_res(octomap_resolution_in_meters)) {
    std::ostringstream m;
    m << "octomap_resolution_in_meters = " << octomap_resolution_in_meters
      << " must be finite and > 0";
    return fail(m.str());
  }
  if (bad_res(truth_resolution_in_meters)) {
    std::ostringstream m;
    m << "truth_resolution_in_meters = " << truth_resolution_in_meters << " must be finite and > 0";
    return fail(m.str());
  }
  if (max_moves < 1) return fail("max_moves = " + std::to_string(max_moves) + " must be >= 1");
  std::string e;
  if (!camera.IsValid(&e)) return fail("camera " + e);
  if (!map_sensor.IsValid(error) || !strategy.IsValid(error)) return false;
  return anytime.IsValid(error);
}

std::unique_ptr<NavigationWorld> NavigationWorld::Create(const maps::World& world,
                                                         const Navigation3DOptions& options,
                                                         std::string* error) {
  if (!options.IsValid(error)) return nullptr;
  auto w = std::unique_ptr<NavigationWorld>(new NavigationWorld());
  w->world_ = world;
  maps::VoxeliseOptions vo;
  vo.resolution_in_meters = options.truth_resolution_in_meters;
  w->scene_ = sim::CollisionScene::Create(sim::ObstaclesFromWorld(world),
                                          sim::CollisionSceneOptions{}, error);
  if (!w->scene_) return nullptr;
  w->strategy_ = sim::MakeStrategy(sim::Strategy::kSmooth, options.strategy);
  const double cell = options.strategy.cell_size_in_meters;
  const GridGeometry full = maps::WorldGrid(world, cell);
  const int nz = std::min(full.nz(), w->strategy_.num_layers);
  w->grid_ = GridGeometry(full.nx(), full.ny(), nz, cell, full.origin());
  std::string e;
  maps::RiskOcTreeOptions to;
  to.planning_grid = w->grid_;
  to.risk = w->strategy_.risk;
  to.sensor = options.map_sensor;
  if (!to.IsValid(options.octomap_resolution_in_meters, &e)) {
    if (error) *error = "planning grid over the agent's map: " + e;
    return nullptr;
  }
  w->true_risk_ = std::make_unique<DenseRiskMap>(maps::VoxeliseWorldToGrid(world, w->grid_, vo),
                                                 w->strategy_.risk);
  return w;
}

bool NavigationWorld::CheckEndpoint(const Cell& c, const std::string& what,
                                    std::string* error) const {
  auto fail = [&](const std::string& s) {
    if (error) *error = what + " " + ToString(c) + ": " + s;
    return false;
  };
  if (!grid_.Contains(c)) {
    return fail("outside the planning grid (cells 0.." + std::to_string(grid_.nx() - 1) + " x 0.." +
                std::to_string(grid_.ny() - 1) + " x 0.." + std::to_string(grid_.nz() - 1) + ")");
  }
  const CellId id = grid_.Id(c);
  if (!true_risk_->IsKnown(id)) return fail("unknown in the ground truth (outside the world)");
  if (true_risk_->grid().Occupancy(id) > 0.5f) return fail("inside an obstacle of the world");
  const double ceiling = strategy_.cost.max_cell_risk;
  if (!strategy_.cost.AllowsCellRisk(true_risk_->Risk(id))) {
    return fail("its true risk " + std::to_string(true_risk_->Risk(id)) +
                " exceeds the risk ceiling " + std::to_string(ceiling) +
                " (too close to an obstacle)");
  }
  return true;
}

bool NavigationWorld::CheckReachable(const Problem3D& p, std::string* error) const {
  const CellGraph3D<DenseRiskMap> graph(*true_risk_, strategy_.cost, Connectivity::k10);
  BestFirstSearch<CellGraph3D<DenseRiskMap>> search(graph);
  const SearchSummary s = search.Solve({p.start, kAnyHeading, p.goal}, SearchOptions{});
  if (s.solved()) return true;
  if (error) {
    *error = "goal " + ToString(p.goal) + " cannot be reached from start " + ToString(p.start) +
             " in the true map (" + std::string(EnumToString(s.status)) + ")";
  }
  return false;
}

std::vector<Problem3D> NavigationWorld::RandomProblems(int count, int layer,
                                                       double min_distance_in_meters,
                                                       std::uint64_t seed) const {
  sim::Rng rng(seed);
  std::vector<Problem3D> out;
  const double min_cells = min_distance_in_meters / grid_.resolution();
  for (int attempt = 0; static_cast<int>(out.size()) < count && attempt < 1000 * count; ++attempt) {
    auto pick = [&] {
      return Cell{static_cast<int>(rng.UniformInt(static_cast<std::uint64_t>(grid_.nx()))),
                  static_cast<int>(rng.UniformInt(static_cast<std::uint64_t>(grid_.ny()))), layer};
    };
    const Problem3D p{pick(), pick()};
    const double dx = p.goal.x - p.start.x, dy = p.goal.y - p.start.y;
    if (std::sqrt(dx * dx + dy * dy) < min_cells) continue;
    if (!CheckEndpoint(p.start, "start", nullptr) || !CheckEndpoint(p.goal, "goal", nullptr)) {
      continue;
    }
    if (!CheckReachable(p, nullptr)) continue;
    out.push_back(p);
  }
  return out;
}

}  // namespace riskplan::experiments
