// A mission's options and its construction: the planning grid, map and planner for the world,
// and the start and goals (internal/mission_goals.h). The flight is in mission_run.cc, the log
// header and the reports in mission_report.cc.
#include "riskplan/sim/mission.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "riskplan/core/memory_budget.h"
#include "riskplan/core/option_checks.h"
#include "riskplan/sim/internal/mission_goals.h"
#include "riskplan/sim/internal/mission_support.h"
#include "riskplan/sim/world_adapter.h"

namespace riskplan::sim {

using internal::E;
using internal::Num;
using internal::Vec;

bool MissionOptions::IsValid(std::string* error) const {
  std::string e;
  auto sub = [&](const char* what, bool ok) {
    if (!ok && error) *error = std::string(what) + ": " + e;
    return ok;
  };
  if (!sub("strategy_parameters", strategy_parameters.IsValid(&e))) return false;
  if (!sub("planner", planner.IsValid(&e))) return false;
  if (!sub("vehicle", vehicle.IsValid(&e))) return false;
  if (!sub("controller", controller.IsValid(&e))) return false;
  if (!sub("follower", follower.IsValid(&e))) return false;
  if (!sub("camera", camera.IsValid(&e))) return false;
  if (!sub("distance_sensor", distance_sensor.IsValid(&e))) return false;
  if (!sub("wind", wind.IsValid(&e))) return false;
  if (!sub("scene", scene.IsValid(&e))) return false;
  if (!sub("map_sensor", map_sensor.IsValid(&e))) return false;
  std::ostringstream m;
  RequirePositive(m, "map_resolution_in_meters", map_resolution_in_meters);
  RequirePositive(m, "goal_tolerance_in_meters", goal_tolerance_in_meters);
  RequirePositive(m, "goal_timeout_in_seconds", goal_timeout_in_seconds);
  RequirePositive(m, "physics_rate_in_hertz", physics_rate_in_hertz);
  RequirePositive(m, "goal_clearance_in_meters", goal_clearance_in_meters);
  RequirePositive(m, "traverse_clearance_in_meters", traverse_clearance_in_meters);
  RequireNonNegative(m, "scan_yaw_rate_in_radians_per_second", scan_yaw_rate_in_radians_per_second);
  if (m.str().empty()) {
    const double ratio = strategy_parameters.cell_size_in_meters / map_resolution_in_meters;
    if (std::abs(ratio - std::round(ratio)) > 1e-9 || std::round(ratio) < 1) {
      m << "map_resolution_in_meters = " << map_resolution_in_meters
        << " must divide strategy_parameters.cell_size_in_meters = "
        << strategy_parameters.cell_size_in_meters;
    }
  }
  if (m.str().empty() && num_goals < 1 && goals.empty()) {
    m << "num_goals = " << num_goals << " must be >= 1";
  }
  if (m.str().empty() && !(min_goal_separation_in_meters >= 0.0)) {
    m << "min_goal_separation_in_meters = " << min_goal_separation_in_meters << " must be >= 0";
  }
  if (m.str().empty() && !(log_rate_in_hertz >= 0.0 && std::isfinite(log_rate_in_hertz))) {
    m << "log_rate_in_hertz = " << log_rate_in_hertz << " must be finite and >= 0 (0: every step)";
  }
  if (m.str().empty() && camera.rate_in_hertz > physics_rate_in_hertz) {
    m << "camera.rate_in_hertz = " << camera.rate_in_hertz
      << " must not exceed physics_rate_in_hertz = " << physics_rate_in_hertz;
  }
  if (m.str().empty() && start && !start->allFinite()) m << "start must be finite";
  for (std::size_t i = 0; i < goals.size() && m.str().empty(); ++i) {
    if (!goals[i].allFinite()) m << "goals[" << i << "] must be finite";
  }
  return FinishOptionChecks(m, error);
}

double MissionOptions::CorridorTolerance() const {
  if (corridor_tolerance_in_meters >= 0.0) return corridor_tolerance_in_meters;
  return std::max(0.0,
                  0.5 * strategy_parameters.cell_size_in_meters - vehicle.body_radius_in_meters);
}

maps::SensorModelOptions MapSensorForPreset(RiskPreset preset) {
  return preset == RiskPreset::kReference ? maps::SensorModelOptions::Reference()
                                          : maps::SensorModelOptions::OctoMapDefault();
}

Mission::~Mission() = default;

std::unique_ptr<Mission> Mission::Create(const maps::World& world, const MissionOptions& options,
                                         std::string* error) {
  if (!options.IsValid(error)) return nullptr;
  std::unique_ptr<Mission> m(new Mission());
  m->options_ = options;
  m->world_ = world;
  m->obstacles_ = ObstaclesFromWorld(world);
  m->strategy_ = MakeStrategy(options.strategy, options.strategy_parameters);
  std::string e;
  m->scene_ = CollisionScene::Create(m->obstacles_, options.scene, &e);
  if (!m->scene_) {
    if (error) *error = "world '" + world.name + "': " + e;
    return nullptr;
  }

  // The planning grid: the world's x-y extent in whole cells, strategy layers from the ground.
  const double res = options.strategy_parameters.cell_size_in_meters;
  const Eigen::Vector3d lo = m->obstacles_.bounds_min_in_meters;
  const Eigen::Vector3d hi = m->obstacles_.bounds_max_in_meters;
  const Point3 origin{std::floor(lo.x() / res) * res, std::floor(lo.y() / res) * res,
                      m->obstacles_.has_ground ? m->obstacles_.ground_z_in_meters : lo.z()};
  const int nx = static_cast<int>(std::ceil((hi.x() - origin.x) / res - 1e-9));
  const int ny = static_cast<int>(std::ceil((hi.y() - origin.y) / res - 1e-9));
  const int nz = m->strategy_.num_layers;
  // The world's extent sets the planning grid's size: check it against the memory budget before
  // the grid and the live map's dense layers are allocated.
  const double cells = std::ceil((hi.x() - origin.x) / res) * std::ceil((hi.y() - origin.y) / res) *
                       static_cast<double>(nz);
  if (const std::string over = CheckMemoryBudget(
          cells * kBytesPerMapCell,
          "world '" + world.name + "': bounds " + Num(hi.x() - lo.x()) + " x " +
              Num(hi.y() - lo.y()) + " m give a planning grid of " + Num(cells) + " cells, which");
      !over.empty()) {
    if (error) *error = over;
    return nullptr;
  }
  maps::RiskOcTreeOptions tree_options;
  tree_options.planning_grid = GridGeometry(nx, ny, nz, res, origin);
  tree_options.risk = m->strategy_.risk;
  tree_options.sensor = options.map_sensor;
  m->map_ = maps::RiskOcTree::Create(options.map_resolution_in_meters, tree_options, &e);
  if (!m->map_) {
    if (error) *error = "map: " + e;
    return nullptr;
  }
  m->policy_ = MakeReplanningPolicy(*m->map_, m->strategy_, options.planner, &e);
  if (!m->policy_) {
    if (error) *error = "planner: " + e;
    return nullptr;
  }

  const GridGeometry& g = m->map_->geometry();
  const int goal_layer =
      static_cast<int>(std::floor((options.goal_altitude_in_meters - origin.z) / res));
  if (goal_layer < 0 || goal_layer >= nz) {
    if (error) {
      *error = "goal_altitude_in_meters = " + Num(options.goal_altitude_in_meters) +
               " is outside the planning grid's " + Num(origin.z) + " .. " +
               Num(origin.z + nz * res) + " m";
    }
    return nullptr;
  }
  const internal::GoalLayer layer{&g, m->scene_.get(), nx, ny, goal_layer};

  // The start.
  if (options.start) {
    m->start_ = *options.start;
  } else if (!internal::ChooseStart(layer, lo, hi, options, world.name, &m->start_, error)) {
    return nullptr;
  }
  Cell start_cell;
  if (!g.CellAt({m->start_.x(), m->start_.y(), m->start_.z()}, &start_cell)) {
    if (error) {
      *error = "start (" + Vec(m->start_) + ") is outside the planning grid (" +
               Vec(E(g.origin())) + ") .. (" +
               Vec(E(g.origin()) + res * Eigen::Vector3d(nx, ny, nz)) + ") of world '" +
               world.name + "'";
    }
    return nullptr;
  }
  {
    const NearestObstacle n = Nearest(m->obstacles_, m->start_);
    const double hull = n.signed_distance_in_meters - options.vehicle.body_radius_in_meters;
    if (hull < options.distance_sensor.crash_distance_in_meters) {
      if (error) {
        *error = "start (" + Vec(m->start_) + ") is " +
                 (n.signed_distance_in_meters < 0 ? std::string("inside ")
                                                  : "within the crash distance of ") +
                 n.what + " (hull distance " + Num(hull) + " m) in world '" + world.name +
                 "': the vehicle cannot start there";
      }
      return nullptr;
    }
  }

  if (!options.goals.empty()) {
    if (!internal::CheckExplicitGoals(options, g, origin, res, m->strategy_, m->obstacles_,
                                      &m->goals_, error)) {
      return nullptr;
    }
    return m;
  }
  if (!internal::DrawRandomGoals(layer, options, world.name, m->start_, start_cell, &m->goals_,
                                 error)) {
    return nullptr;
  }
  return m;
}

}  // namespace riskplan::sim
