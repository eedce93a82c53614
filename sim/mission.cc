#include "riskplan/sim/mission.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <deque>
#include <iomanip>
#include <limits>
#include <numbers>
#include <sstream>

#include "riskplan/core/memory_budget.h"
#include "riskplan/core/statistics.h"
#include "riskplan/revision.h"  // generated: cmake/RiskplanRevision.cmake
#include "riskplan/sim/random.h"
#include "riskplan/sim/world_adapter.h"

namespace riskplan::sim {
namespace {

using Clock = std::chrono::steady_clock;

// CPU time of the calling thread, seconds.
double ThreadCpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Adds the thread CPU time of a scope to *acc.
class ScopedTimer {
 public:
  explicit ScopedTimer(double* acc) : acc_(acc), start_(ThreadCpuSeconds()) {}
  ~ScopedTimer() { *acc_ += ThreadCpuSeconds() - start_; }

 private:
  double* acc_;
  double start_;
};

// Random-stream numbers of Rng::DeriveSeed.
constexpr std::uint64_t kCameraStream = 1;
constexpr std::uint64_t kWindStream = 2;
constexpr std::uint64_t kGoalStream = 3;

std::string Num(double v) {
  std::ostringstream s;
  s << std::setprecision(10) << v;
  return s.str();
}
std::string Vec(const Eigen::Vector3d& v) {
  return Num(v.x()) + " " + Num(v.y()) + " " + Num(v.z());
}

Eigen::Vector3d E(const Point3& p) { return {p.x, p.y, p.z}; }

// planners/statistics.h's definitions; 0 for a mission without plans.
double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  return q == 0.5 ? Median(std::move(v)) : Percentile(std::move(v), q);
}

// The height-prior band of an altitude (HeightPrior::At's semantics).
int BandOf(const HeightPrior& prior, double altitude) {
  int band = 0;
  for (std::size_t i = 0; i < prior.min_altitude_in_meters.size(); ++i) {
    if (altitude >= prior.min_altitude_in_meters[i]) band = static_cast<int>(i);
  }
  return band;
}

}  // namespace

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
  auto positive = [&](const char* name, double v) {
    if (m.str().empty() && !(v > 0.0 && std::isfinite(v))) {
      m << name << " = " << v << " must be finite and > 0";
    }
  };
  positive("map_resolution_in_meters", map_resolution_in_meters);
  positive("goal_tolerance_in_meters", goal_tolerance_in_meters);
  positive("goal_timeout_in_seconds", goal_timeout_in_seconds);
  positive("physics_rate_in_hertz", physics_rate_in_hertz);
  positive("goal_clearance_in_meters", goal_clearance_in_meters);
  positive("traverse_clearance_in_meters", traverse_clearance_in_meters);
  if (m.str().empty() && !(scan_yaw_rate_in_radians_per_second >= 0.0 &&
                           std::isfinite(scan_yaw_rate_in_radians_per_second))) {
    m << "scan_yaw_rate_in_radians_per_second = " << scan_yaw_rate_in_radians_per_second
      << " must be finite and >= 0";
  }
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
  if (m.str().empty()) return true;
  if (error) *error = m.str();
  return false;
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
  auto centre = [&](int x, int y) { return E(g.Center(Cell{x, y, goal_layer})); };
  auto clearance = [&](const Eigen::Vector3d& p) { return m->scene_->SignedDistance(p); };

  // The start.
  if (options.start) {
    m->start_ = *options.start;
  } else {
    const Eigen::Vector3d mid = 0.5 * (lo + hi);
    double best = std::numeric_limits<double>::infinity();
    for (int y = 0; y < ny; ++y) {
      for (int x = 0; x < nx; ++x) {
        const Eigen::Vector3d c = centre(x, y);
        if (clearance(c) < options.goal_clearance_in_meters) continue;
        const double d = (c - mid).head<2>().squaredNorm();
        if (d < best) {
          best = d;
          m->start_ = c;
        }
      }
    }
    if (!std::isfinite(best)) {
      if (error) {
        *error = "world '" + world.name + "' has no cell on the goal layer with " +
                 Num(options.goal_clearance_in_meters) + " m clearance to start from";
      }
      return nullptr;
    }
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
    for (std::size_t i = 0; i < options.goals.size(); ++i) {
      const Eigen::Vector3d& p = options.goals[i];
      Cell c;
      if (!g.CellAt({p.x(), p.y(), p.z()}, &c)) {
        if (error)
          *error = "goal " + std::to_string(i) + " (" + Vec(p) + ") is outside the planning grid";
        return nullptr;
      }
      if (m->strategy_.single_layer && c.z != m->strategy_.layer) {
        if (error) {
          *error = "goal " + std::to_string(i) + " (" + Vec(p) + ") is not on the layer the " +
                   std::string(EnumToString(options.strategy)) + " strategy flies (" +
                   Num(origin.z + m->strategy_.layer * res) + " to " +
                   Num(origin.z + (m->strategy_.layer + 1) * res) + " m)";
        }
        return nullptr;
      }
      const NearestObstacle n = Nearest(m->obstacles_, p);
      if (n.signed_distance_in_meters < options.goal_clearance_in_meters) {
        if (error) {
          *error = "goal " + std::to_string(i) + " (" + Vec(p) + ") is " +
                   (n.signed_distance_in_meters < 0 ? std::string("inside ") : "too close to ") +
                   n.what + " (distance " + Num(n.signed_distance_in_meters) +
                   " m, goal_clearance_in_meters " + Num(options.goal_clearance_in_meters) + ")";
        }
        return nullptr;
      }
      m->goals_.push_back(p);
    }
    return m;
  }

  // Random goals reachable from the start's x-y cell on the goal layer (file comment of mission.h).
  std::vector<std::uint8_t> free(static_cast<std::size_t>(nx) * ny, 0);
  for (int y = 0; y < ny; ++y) {
    for (int x = 0; x < nx; ++x) {
      free[static_cast<std::size_t>(x + nx * y)] =
          clearance(centre(x, y)) >= options.traverse_clearance_in_meters;
    }
  }
  std::vector<std::uint8_t> reached(free.size(), 0);
  std::deque<int> queue;
  const int s = start_cell.x + nx * start_cell.y;
  if (free[static_cast<std::size_t>(s)]) {
    reached[static_cast<std::size_t>(s)] = 1;
    queue.push_back(s);
  }
  while (!queue.empty()) {
    const int v = queue.front();
    queue.pop_front();
    const int x = v % nx, y = v / nx;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int ux = x + dx, uy = y + dy;
        if ((dx == 0 && dy == 0) || ux < 0 || uy < 0 || ux >= nx || uy >= ny) continue;
        const auto at = [&](int ax, int ay) {
          return free[static_cast<std::size_t>(ax + nx * ay)];
        };
        if (!at(ux, uy) || (dx != 0 && dy != 0 && (!at(x + dx, y) || !at(x, y + dy)))) continue;
        const std::size_t u = static_cast<std::size_t>(ux + nx * uy);
        if (!reached[u]) {
          reached[u] = 1;
          queue.push_back(static_cast<int>(u));
        }
      }
    }
  }
  std::vector<Eigen::Vector3d> candidates;
  for (int y = 0; y < ny; ++y) {
    for (int x = 0; x < nx; ++x) {
      const Eigen::Vector3d c = centre(x, y);
      if (reached[static_cast<std::size_t>(x + nx * y)] &&
          clearance(c) >= options.goal_clearance_in_meters) {
        candidates.push_back(c);
      }
    }
  }
  Rng rng(Rng::DeriveSeed(options.seed, kGoalStream));
  Eigen::Vector3d previous = m->start_;
  for (int i = 0; i < options.num_goals; ++i) {
    std::vector<const Eigen::Vector3d*> far;
    for (const Eigen::Vector3d& c : candidates) {
      if ((c - previous).norm() >= options.min_goal_separation_in_meters) far.push_back(&c);
    }
    if (far.empty()) {
      if (error) {
        *error = "world '" + world.name + "': no goal cell reachable from the start (" +
                 Vec(m->start_) + ") at least " + Num(options.min_goal_separation_in_meters) +
                 " m from goal " + std::to_string(i - 1) + " (" +
                 std::to_string(candidates.size()) + " reachable cells with " +
                 Num(options.goal_clearance_in_meters) + " m clearance)";
      }
      return nullptr;
    }
    previous = *far[rng.UniformInt(far.size())];
    m->goals_.push_back(previous);
  }
  return m;
}

void Mission::WriteLogHeader(FlightLogWriter* log,
                             const std::vector<std::pair<std::string, std::string>>& extra) const {
  log->Header("format", std::string(kFlightLogMagic));
  log->Header("format_version", std::to_string(kFlightLogVersion));
  log->Header("git_revision", BuildRevision());
  for (const auto& [k, v] : extra) log->Header(k, v);
  log->Header("seed", std::to_string(options_.seed));
  log->Header("world.name", world_.name);
  log->Header("world.source", world_.source);
  log->Header("world.bounds",
              Vec(obstacles_.bounds_min_in_meters) + " " + Vec(obstacles_.bounds_max_in_meters));
  log->Header("world.ground", obstacles_.has_ground ? Num(obstacles_.ground_z_in_meters) : "none");
  log->Header("strategy", strategy_.Describe());
  log->Header("planner", policy_->Name());
  const GridGeometry& g = map_->geometry();
  log->Header("planning_grid", std::to_string(g.nx()) + " " + std::to_string(g.ny()) + " " +
                                   std::to_string(g.nz()) + " cells of " + Num(g.resolution()) +
                                   " m from " + Vec(E(g.origin())));
  log->Header("start", Vec(start_));
  for (const auto& [k, v] : DescribeOptions(options_)) log->Header(k, v);
  for (std::size_t i = 0; i < obstacles_.boxes.size(); ++i) {
    const BoxObstacle& b = obstacles_.boxes[i];
    log->Write(BoxRecord{b.name, b.center_in_meters.x(), b.center_in_meters.y(),
                         b.center_in_meters.z(), b.size_in_meters.x(), b.size_in_meters.y(),
                         b.size_in_meters.z(), b.yaw_in_radians});
  }
  for (const CylinderObstacle& c : obstacles_.cylinders) {
    log->Write(CylinderRecord{c.name, c.base_center_in_meters.x(), c.base_center_in_meters.y(),
                              c.base_center_in_meters.z(), c.radius_in_meters, c.height_in_meters});
  }
  for (const maps::Surface& s : world_.surfaces) {
    log->Write(
        SurfaceRecord{s.label, s.center_x, s.center_y, s.size_x, s.size_y, s.yaw_in_radians});
  }
  for (std::size_t i = 0; i < goals_.size(); ++i) {
    log->Write(GoalRecord{static_cast<int>(i), goals_[i].x(), goals_[i].y(), goals_[i].z()});
  }
}

MissionSummary Mission::Run(FlightLogWriter* log,
                            const std::function<void(const MissionProgress&)>& progress,
                            double progress_interval) {
  const auto wall_start = Clock::now();
  const double cpu_start = ThreadCpuSeconds();
  const MissionOptions& o = options_;
  MissionSummary summary;
  if (ran_) {
    summary.status = MissionStatus::kInvalid;
    summary.message = "a mission flies once (its map and planner keep the first flight's state)";
    return summary;
  }
  ran_ = true;
  TimeSplit& split = summary.time_split;
  const double dt = 1.0 / o.physics_rate_in_hertz;
  const GridGeometry& g = map_->geometry();

  WindOptions wind = o.wind;
  wind.seed = Rng::DeriveSeed(o.seed, kWindStream);
  DepthCameraOptions camera_options = o.camera;
  camera_options.seed = Rng::DeriveSeed(o.seed, kCameraStream);
  DepthCamera camera(camera_options);
  Quadrotor quad(scene_.get(), o.vehicle, wind, start_, 0.0);
  CascadedController controller(o.controller, o.vehicle, o.scene.gravity_in_meters_per_second2);
  PathFollowerOptions follower_options = o.follower;
  follower_options.max_up_speed_in_meters_per_second =
      o.controller.max_up_speed_in_meters_per_second;
  follower_options.max_down_speed_in_meters_per_second =
      o.controller.max_down_speed_in_meters_per_second;
  follower_options.view_half_angle_in_radians =
      std::min(std::numbers::pi, 0.5 * o.camera.horizontal_fov_in_radians);
  PathFollower follower(follower_options);
  follower.Hold(start_);

  summary.goals.resize(goals_.size());
  for (std::size_t i = 0; i < goals_.size(); ++i) {
    summary.goals[i].index = static_cast<int>(i);
    summary.goals[i].position_in_meters = goals_[i];
  }

  // Physics steps are counted in integers so event times do not drift with rounding.
  const std::int64_t steps_per_frame =
      std::max<std::int64_t>(1, std::llround(o.physics_rate_in_hertz / o.camera.rate_in_hertz));
  const std::int64_t steps_per_log =
      o.log_rate_in_hertz > 0
          ? std::max<std::int64_t>(1, std::llround(o.physics_rate_in_hertz / o.log_rate_in_hertz))
          : 1;
  const std::int64_t steps_per_progress =
      std::max<std::int64_t>(1, std::llround(progress_interval * o.physics_rate_in_hertz));
  const std::int64_t steps_per_goal =
      std::llround(o.goal_timeout_in_seconds * o.physics_rate_in_hertz);

  std::vector<double> latencies;
  DepthFrame frame;
  int goal = 0;
  std::int64_t goal_start_step = 0;
  double goal_start_energy = 0.0, goal_start_distance = 0.0;
  Eigen::Vector3d leg_start = start_;
  double energy = 0.0, distance = 0.0;
  Setpoint setpoint;
  setpoint.position_in_meters = start_;
  Cell last_cell{-1, -1, -1};
  bool crashed = false;
  bool left_world = false;
  const Eigen::Vector3d world_lo =
      obstacles_.bounds_min_in_meters - Eigen::Vector3d::Constant(kLeftWorldMarginInMeters);
  const Eigen::Vector3d world_hi =
      obstacles_.bounds_max_in_meters + Eigen::Vector3d::Constant(kLeftWorldMarginInMeters);

  // What the map believes about a cell now (as of the last Finalize).
  struct Belief {
    bool inside = false, known = false;
    double occupancy = 0, neighbourhood = 0, risk = 0;
    int band = 0;
  };
  auto belief = [&](const Cell& c) {
    Belief b;
    if (!g.Contains(c)) return b;
    b.inside = true;
    const CellId id = g.Id(c);
    b.known = map_->IsKnown(id);
    b.occupancy = b.known ? map_->CellOccupancy(id) : 0.0;
    const maps::RiskOcTree::RiskTerms terms = map_->Terms(id);
    b.neighbourhood = terms.neighbourhood;
    b.risk = terms.risk;
    b.band = BandOf(strategy_.risk.height_prior, g.Center(c).z - g.origin().z);
    return b;
  };
  auto cell_of = [&](const Eigen::Vector3d& p) {
    Cell c;
    if (!g.CellAt({p.x(), p.y(), p.z()}, &c)) c = {-1, -1, -1};
    return c;
  };
  // Ground truth: does a solid overlap the cell (maps' voxel rule, maps/voxelise.h)?
  auto truth_occupied = [&](const Cell& c) {
    const Point3 lo_corner{g.origin().x + c.x * g.resolution(), g.origin().y + c.y * g.resolution(),
                           g.origin().z + c.z * g.resolution()};
    const maps::Bounds block{
        lo_corner,
        {lo_corner.x + g.resolution(), lo_corner.y + g.resolution(), lo_corner.z + g.resolution()}};
    constexpr double kEpsilon = 1e-6;
    if (world_.ground.present && maps::TestBlock(world_.ground, block, kEpsilon).overlaps)
      return true;
    for (const maps::Box& b : world_.boxes) {
      if (maps::TestBlock(b, block, kEpsilon).overlaps) return true;
    }
    for (const maps::Cylinder& cyl : world_.cylinders) {
      if (maps::TestBlock(cyl, block, kEpsilon).overlaps) return true;
    }
    return false;
  };

  // Crash attribution (sim/crash_attribution.h).
  const double corridor = o.CorridorTolerance();
  summary.corridor_tolerance_in_meters = corridor;
  bool path_legal = true;  // the path being flown, when it was planned
  // The path flown before the current one: until the vehicle is back within the tolerance of the
  // current path, it is still inside cells the previous plan made legal (a new plan seldom starts
  // in the direction the vehicle is moving, and it cannot turn on the spot), and a failed plan
  // stops the vehicle on it.
  std::vector<Eigen::Vector3d> previous_path;
  const CellRiskFormula& formula = map_->formula();
  auto legal_when_planned = [&](const std::vector<Cell>& cells) {
    for (std::size_t i = 1; i < cells.size(); ++i) {
      if (!g.Contains(cells[i])) return false;
      const CellId id = g.Id(cells[i]);
      if (!strategy_.cost.AllowsCellRisk(map_->Risk(id)) ||
          formula.IsObstacle(map_->Evidence(id))) {
        return false;
      }
    }
    return true;
  };
  // Whether a solid within reach of the hull was an obstacle in the map before the crash.
  auto obstacle_observed = [&](const Eigen::Vector3d& p, const NearestObstacle& n) {
    if (n.what == "ground") {
      return strategy_.risk.ground_is_occupied || strategy_.risk.ground_clearance_in_meters > 0.0;
    }
    const double reach =
        o.vehicle.body_radius_in_meters + o.distance_sensor.crash_distance_in_meters + 0.05;
    Cell lo, hi;
    const Eigen::Vector3d r = Eigen::Vector3d::Constant(reach);
    const Eigen::Vector3d a = p - r, b = p + r;
    lo = {static_cast<int>(std::floor((a.x() - g.origin().x) / g.resolution())),
          static_cast<int>(std::floor((a.y() - g.origin().y) / g.resolution())),
          static_cast<int>(std::floor((a.z() - g.origin().z) / g.resolution()))};
    hi = {static_cast<int>(std::floor((b.x() - g.origin().x) / g.resolution())),
          static_cast<int>(std::floor((b.y() - g.origin().y) / g.resolution())),
          static_cast<int>(std::floor((b.z() - g.origin().z) / g.resolution()))};
    for (int z = lo.z; z <= hi.z; ++z)
      for (int y = lo.y; y <= hi.y; ++y)
        for (int x = lo.x; x <= hi.x; ++x) {
          const Cell c{x, y, z};
          if (g.Contains(c) && truth_occupied(c) && formula.IsObstacle(map_->Evidence(g.Id(c))))
            return true;
        }
    return false;
  };

  policy_->SetGoal(goals_[0]);
  std::int64_t step = 0;
  auto end_goal = [&](GoalOutcome outcome) {
    GoalSummary& gs = summary.goals[static_cast<std::size_t>(goal)];
    gs.outcome = outcome;
    gs.traversal_time_in_seconds = static_cast<double>(step - goal_start_step) * dt;
    gs.energy_in_joules = energy - goal_start_energy;
    gs.distance_flown_in_meters = distance - goal_start_distance;
    gs.straight_distance_in_meters = (goals_[static_cast<std::size_t>(goal)] - leg_start).norm();
    if (outcome == GoalOutcome::kReached) ++summary.goals_reached;
    if (outcome == GoalOutcome::kTimedOut) ++summary.goals_timed_out;
    if (log) {
      ScopedTimer t(&split.logging);
      log->Write(GoalEventRecord{static_cast<double>(step) * dt, goal,
                                 std::string(EnumToString(outcome)), gs.traversal_time_in_seconds,
                                 gs.energy_in_joules, gs.distance_flown_in_meters, gs.plans,
                                 gs.expansions, gs.first_plan_cost});
    }
  };

  while (true) {
    const double t = static_cast<double>(step) * dt;
    const VehicleState& state = quad.state();

    // Sensing, mapping and planning at the camera rate.
    if (step % steps_per_frame == 0) {
      {
        ScopedTimer timer(&split.ray_casting);
        camera.Capture(*scene_, state.position_in_meters, state.orientation, t, &frame);
      }
      std::vector<CellId> changed;
      {
        ScopedTimer timer(&split.map_update);
        map_->InsertScan(frame.ToScan());
        changed = map_->Finalize();
      }
      ++summary.depth_frames;
      summary.changed_cells += static_cast<std::int64_t>(changed.size());
      std::optional<PlanResult> plan;
      const ReplanInput input{t, state.position_in_meters, state.velocity_in_meters_per_second,
                              changed};
      {
        ScopedTimer timer(&split.planning);
        plan = policy_->OnMapUpdate(input);
      }
      if (plan && plan_observer_) plan_observer_(goal, input, *plan);
      if (plan) {
        GoalSummary& gs = summary.goals[static_cast<std::size_t>(goal)];
        ++summary.plans;
        ++gs.plans;
        gs.expansions += plan->summary.expansions;
        summary.expansions += plan->summary.expansions;
        latencies.push_back(plan->wall_time_in_seconds);
        if (plan->summary.status == SearchStatus::kBudgetExhausted) ++summary.budget_stopped_plans;
        if (plan->summary.solved()) {
          if (gs.first_plan_cost == 0.0) gs.first_plan_cost = plan->summary.cost;
          path_legal = legal_when_planned(plan->cells);
          if (follower.path().size() >= 2) previous_path = follower.path();
          follower.SetPath(plan->waypoints);
        } else {
          ++summary.failed_plans;
          // A blocked path or a new goal without a path: stop, look around, and wait for the
          // next plan (a plan failing at the rate keeps the current path, or the scan).
          if (plan->trigger != PlanTrigger::kRate && !follower.scanning()) {
            if (follower.path().size() >= 2) previous_path = follower.path();
            path_legal = true;  // holding where it is
            follower.HoldAndScan(state.position_in_meters, o.scan_yaw_rate_in_radians_per_second);
          }
        }
        if (log) {
          ScopedTimer timer(&split.logging);
          log->Write(PlanRecord{t, goal, std::string(EnumToString(plan->trigger)),
                                std::string(EnumToString(plan->summary.status)), plan->summary.cost,
                                plan->summary.expansions, static_cast<int>(plan->cells.size()),
                                static_cast<int>(plan->waypoints.size()), plan->start_repaired,
                                plan->goal_repaired, plan->wall_time_in_seconds});
        }
      }
    }

    // Control.
    {
      ScopedTimer timer(&split.control);
      setpoint = follower.Update(state, dt);
      quad.SetThrustCommands(controller.Update(state, setpoint, dt));
    }
    // Physics.
    const Eigen::Vector3d before = state.position_in_meters;
    double hull = 0.0;
    CrashCause cause = CrashCause::kNone;
    {
      ScopedTimer timer(&split.physics);
      quad.Step(dt);
      hull = HullDistanceInMeters(*scene_, quad.state().position_in_meters,
                                  o.vehicle.body_radius_in_meters);
      cause = CheckCrash(o.distance_sensor, hull, quad.InContact());
    }
    ++step;
    const VehicleState& now = quad.state();
    double cross_track = 0.0;
    {
      ScopedTimer timer(&split.control);
      cross_track = follower.CrossTrackDistance(now.position_in_meters);
      if (!previous_path.empty()) {
        if (cross_track <= corridor) {
          previous_path.clear();  // back on the current path
        } else {
          cross_track =
              std::min(cross_track, DistanceToPolyline(previous_path, now.position_in_meters));
        }
      }
      if (follower.path().size() >= 2) {
        summary.max_cross_track_in_meters =
            std::max(summary.max_cross_track_in_meters, cross_track);
      }
    }
    const double power = quad.ElectricalPowerInWatts();
    energy += power * dt;
    distance += (now.position_in_meters - before).norm();

    // Traversals and state records.
    if (log) {
      ScopedTimer timer(&split.logging);
      const Cell c = cell_of(now.position_in_meters);
      const bool new_cell = !(c == last_cell);
      const bool log_state = step % steps_per_log == 0 || cause != CrashCause::kNone;
      if (new_cell || log_state) {
        const Belief b = belief(c);
        if (new_cell && b.inside) {
          log->Write(CellRecord{now.time_in_seconds, goal, c.x, c.y, c.z, b.known, b.occupancy,
                                b.neighbourhood, g.Center(c).z - g.origin().z, b.band, b.risk,
                                truth_occupied(c)});
        }
        if (log_state) {
          // Z-Y-X (yaw, pitch, roll) angles of the body -> world rotation.
          const Eigen::Matrix3d r = now.orientation.toRotationMatrix();
          const double roll = std::atan2(r(2, 1), r(2, 2));
          const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
          const double yaw = std::atan2(r(1, 0), r(0, 0));
          StateRecord s;
          s.time_s = now.time_in_seconds;
          s.x_m = now.position_in_meters.x();
          s.y_m = now.position_in_meters.y();
          s.z_m = now.position_in_meters.z();
          s.vx_mps = now.velocity_in_meters_per_second.x();
          s.vy_mps = now.velocity_in_meters_per_second.y();
          s.vz_mps = now.velocity_in_meters_per_second.z();
          s.roll_rad = roll;
          s.pitch_rad = pitch;
          s.yaw_rad = yaw;
          s.sp_x_m = setpoint.position_in_meters.x();
          s.sp_y_m = setpoint.position_in_meters.y();
          s.sp_z_m = setpoint.position_in_meters.z();
          s.sp_vx_mps = setpoint.velocity_in_meters_per_second.x();
          s.sp_vy_mps = setpoint.velocity_in_meters_per_second.y();
          s.sp_vz_mps = setpoint.velocity_in_meters_per_second.z();
          s.sp_yaw_rad = setpoint.yaw_in_radians;
          s.goal = goal;
          s.cell_x = c.x;
          s.cell_y = c.y;
          s.cell_z = c.z;
          s.known = b.known;
          s.occupancy = b.occupancy;
          s.neighbourhood = b.neighbourhood;
          s.band = b.band;
          s.risk = b.risk;
          s.hull_distance_m = hull;
          s.power_w = power;
          s.energy_j = energy;
          log->Write(s);
        }
      }
      last_cell = c;
    }

    if (cause != CrashCause::kNone) {
      crashed = true;
      ++summary.crashes;
      summary.crash_cause = std::string(EnumToString(cause));
      const NearestObstacle n = Nearest(obstacles_, now.position_in_meters);
      CrashFacts facts;
      facts.path_legal = path_legal;
      facts.cross_track_in_meters = cross_track;
      facts.corridor_tolerance_in_meters = corridor;
      facts.obstacle_observed = obstacle_observed(now.position_in_meters, n);
      const CrashClass crash_class = AttributeCrash(facts);
      summary.crash_attribution = std::string(EnumToString(crash_class));
      summary.crash_is_defect = IsDefect(crash_class);
      if (log) {
        ScopedTimer timer(&split.logging);
        log->Write(CrashRecord{now.time_in_seconds, goal, summary.crash_cause,
                               now.position_in_meters.x(), now.position_in_meters.y(),
                               now.position_in_meters.z(), hull, n.what, summary.crash_attribution,
                               facts.obstacle_observed, path_legal, cross_track});
      }
      summary.message = "crashed (" + summary.crash_cause + ", " + summary.crash_attribution +
                        ") near " + n.what + " at (" + Vec(now.position_in_meters) +
                        ") on the way to goal " + std::to_string(goal);
      end_goal(GoalOutcome::kCrashed);
      break;
    }
    // Out of the world (NaN included): the flight ends here with its own status.
    const Eigen::Vector3d& p = now.position_in_meters;
    if (!((p.array() >= world_lo.array()).all() && (p.array() <= world_hi.array()).all())) {
      left_world = true;
      std::ostringstream m;
      m << "left the world at (" << Vec(p) << "), more than " << kLeftWorldMarginInMeters
        << " m beyond its bounds (" << Vec(obstacles_.bounds_min_in_meters) << ") .. ("
        << Vec(obstacles_.bounds_max_in_meters) << "), on the way to goal " << goal;
      summary.message = m.str();
      end_goal(GoalOutcome::kLeftWorld);
      break;
    }

    // Goals.
    const bool reached = (now.position_in_meters - goals_[static_cast<std::size_t>(goal)]).norm() <
                         o.goal_tolerance_in_meters;
    const bool timed_out = step - goal_start_step >= steps_per_goal;
    if (reached || timed_out) {
      end_goal(reached ? GoalOutcome::kReached : GoalOutcome::kTimedOut);
      ++goal;
      if (goal >= static_cast<int>(goals_.size())) break;
      goal_start_step = step;
      goal_start_energy = energy;
      goal_start_distance = distance;
      leg_start = now.position_in_meters;
      policy_->SetGoal(goals_[static_cast<std::size_t>(goal)]);
    }

    if (progress && step % steps_per_progress == 0) {
      MissionProgress p;
      p.simulated_time_in_seconds = now.time_in_seconds;
      p.wall_time_in_seconds = std::chrono::duration<double>(Clock::now() - wall_start).count();
      p.goal = goal;
      p.num_goals = static_cast<int>(goals_.size());
      p.goals_reached = summary.goals_reached;
      progress(p);
    }
  }

  summary.status = crashed      ? MissionStatus::kCrashed
                   : left_world ? MissionStatus::kLeftWorld
                                : MissionStatus::kCompleted;
  summary.simulated_time_in_seconds = static_cast<double>(step) * dt;
  summary.energy_in_joules = energy;
  summary.distance_flown_in_meters = distance;
  summary.rays_cast = camera.rays_cast();
  for (const GoalSummary& gs : summary.goals) summary.path_cost += gs.first_plan_cost;
  summary.latency_median_in_seconds = Quantile(latencies, 0.5);
  summary.latency_p95_in_seconds = Quantile(latencies, 0.95);
  summary.latency_max_in_seconds =
      latencies.empty() ? 0.0 : *std::max_element(latencies.begin(), latencies.end());
  summary.wall_time_in_seconds = std::chrono::duration<double>(Clock::now() - wall_start).count();
  summary.real_time_factor = summary.wall_time_in_seconds > 0
                                 ? summary.simulated_time_in_seconds / summary.wall_time_in_seconds
                                 : 0.0;
  summary.cpu_time_in_seconds = ThreadCpuSeconds() - cpu_start;
  summary.cpu_real_time_factor =
      summary.cpu_time_in_seconds > 0
          ? summary.simulated_time_in_seconds / summary.cpu_time_in_seconds
          : 0.0;
  if (log) {
    log->Write(EndRecord{
        summary.simulated_time_in_seconds, std::string(EnumToString(summary.status)),
        summary.goals_reached, static_cast<int>(goals_.size()), summary.crashes, energy, distance,
        summary.expansions, summary.plans, summary.wall_time_in_seconds, summary.real_time_factor,
        summary.cpu_time_in_seconds, summary.cpu_real_time_factor});
  }
  return summary;
}

std::string MissionSummary::BriefReport() const {
  std::ostringstream s;
  s << EnumToString(status) << ": " << goals_reached << "/" << goals.size() << " goals reached";
  if (goals_timed_out) s << ", " << goals_timed_out << " timed out";
  if (crashes) s << ", crashed (" << crash_cause << ", " << crash_attribution << ")";
  s << std::fixed << std::setprecision(1) << ", " << simulated_time_in_seconds << " s flown, "
    << distance_flown_in_meters << " m, " << energy_in_joules / 1000.0 << " kJ, " << plans
    << " plans, real-time factor " << real_time_factor << "x wall, " << cpu_real_time_factor
    << "x CPU";
  return s.str();
}

std::string MissionSummary::FullReport() const {
  std::ostringstream s;
  s << BriefReport() << "\n";
  if (!message.empty()) s << "  " << message << "\n";
  s << std::fixed << std::setprecision(3);
  s << "  planning: " << plans << " plans (" << failed_plans << " failed), " << expansions
    << " expansions, path cost (first plans) " << path_cost << ", latency median "
    << latency_median_in_seconds * 1e3 << " ms, p95 " << latency_p95_in_seconds * 1e3 << " ms, max "
    << latency_max_in_seconds * 1e3 << " ms, " << budget_stopped_plans
    << " stopped by the expansion budget\n";
  s << "  following: largest distance from the planned path " << max_cross_track_in_meters
    << " m (corridor tolerance " << corridor_tolerance_in_meters << " m)\n";
  const double total = time_split.Total();
  auto part = [&](const char* name, double v) {
    s << "    " << std::left << std::setw(12) << name << std::right << std::setw(9) << v << " s "
      << std::setw(6) << std::setprecision(1) << (total > 0 ? 100.0 * v / total : 0.0) << " %\n"
      << std::setprecision(3);
  };
  s << "  " << simulated_time_in_seconds << " s simulated in " << wall_time_in_seconds
    << " s wall (" << std::setprecision(1) << real_time_factor << "x real time), "
    << std::setprecision(3) << cpu_time_in_seconds << " s CPU (" << std::setprecision(1)
    << cpu_real_time_factor << "x); CPU time split:\n"
    << std::setprecision(3);
  part("physics", time_split.physics);
  part("ray casting", time_split.ray_casting);
  part("map update", time_split.map_update);
  part("planning", time_split.planning);
  part("control", time_split.control);
  part("logging", time_split.logging);
  s << "  " << depth_frames << " depth frames, " << rays_cast << " rays (" << std::setprecision(2)
    << (time_split.ray_casting > 0 ? rays_cast / time_split.ray_casting / 1e6 : 0.0)
    << " M rays/s), " << changed_cells << " changed cells\n";
  s << std::setprecision(1);
  for (const GoalSummary& g : goals) {
    s << "  goal " << std::setw(2) << g.index << " (" << g.position_in_meters.x() << ", "
      << g.position_in_meters.y() << ", " << g.position_in_meters.z() << "): " << std::left
      << std::setw(13) << EnumToString(g.outcome) << std::right;
    if (g.outcome != GoalOutcome::kNotAttempted) {
      s << " " << g.traversal_time_in_seconds << " s, " << g.distance_flown_in_meters
        << " m (straight " << g.straight_distance_in_meters << "), " << g.energy_in_joules / 1000.0
        << " kJ, " << g.plans << " plans, " << g.expansions << " expansions, cost "
        << g.first_plan_cost;
    }
    s << "\n";
  }
  return s.str();
}

std::vector<std::pair<std::string, std::string>> DescribeOptions(const MissionOptions& o) {
  std::vector<std::pair<std::string, std::string>> d;
  auto add = [&](const std::string& k, const std::string& v) { d.emplace_back("option." + k, v); };
  add("mission.strategy", std::string(EnumToString(o.strategy)));
  const StrategyParameters& sp = o.strategy_parameters;
  add("strategy.risk_preset", std::string(EnumToString(sp.risk_preset)));
  add("strategy.cost_preset", std::string(EnumToString(sp.cost_preset)));
  add("strategy.cell_size_in_meters", Num(sp.cell_size_in_meters));
  add("strategy.max_altitude_in_meters", Num(sp.max_altitude_in_meters));
  add("strategy.altitude_2d_in_meters", Num(sp.altitude_2d_in_meters));
  add("strategy.horizontal_cost_per_meter", Num(sp.horizontal_cost_per_meter));
  add("strategy.up_cost_per_meter", Num(sp.up_cost_per_meter));
  add("strategy.down_cost_per_meter", Num(sp.down_cost_per_meter));
  add("strategy.risk_weight", Num(sp.risk_weight));
  add("strategy.neighbour_risk", Num(sp.neighbour_risk));
  add("strategy.risk_scale", Num(sp.risk_scale));
  add("strategy.max_cell_risk", Num(sp.max_cell_risk));
  add("strategy.obstacle_occupancy_threshold", Num(sp.obstacle_occupancy_threshold));
  add("strategy.smooth_factor", Num(sp.smooth_factor));
  add("strategy.vertical_switch_cost", Num(sp.vertical_switch_cost));
  {
    std::string bands, probs;
    for (double v : sp.height_prior.min_altitude_in_meters)
      bands += (bands.empty() ? "" : " ") + Num(v);
    for (double v : sp.height_prior.probability) probs += (probs.empty() ? "" : " ") + Num(v);
    add("strategy.height_prior.min_altitude_in_meters", bands);
    add("strategy.height_prior.probability", probs);
  }
  add("planner.planner", o.planner.planner);
  add("planner.max_expansions", std::to_string(o.planner.max_expansions));
  add("planner.heuristic_weight", Num(o.planner.heuristic_weight));
  add("planner.risk_heuristic", o.planner.risk_heuristic ? "true" : "false");
  add("planner.rate_in_hertz", Num(o.planner.rate_in_hertz));
  add("planner.incremental_rate_in_hertz", Num(o.planner.incremental_rate_in_hertz));
  add("planner.replan_when_path_blocked", o.planner.replan_when_path_blocked ? "true" : "false");
  add("planner.repair_radius_in_cells", std::to_string(o.planner.repair_radius_in_cells));
  const QuadrotorOptions& v = o.vehicle;
  add("vehicle.preset", v.preset);
  add("vehicle.mass_in_kg", Num(v.mass_in_kg));
  add("vehicle.inertia_in_kg_m2", Vec(v.inertia_in_kg_m2));
  {
    std::string pos, spin;
    for (int i = 0; i < 4; ++i) {
      pos += (i ? "; " : "") + Num(v.rotor_positions_in_meters[i].x()) + " " +
             Num(v.rotor_positions_in_meters[i].y());
      spin += (i ? " " : "") + std::to_string(v.rotor_spin[i]);
    }
    add("vehicle.rotor_positions_in_meters", pos);
    add("vehicle.rotor_spin", spin);
  }
  add("vehicle.thrust_coefficient_in_newton_second2", Num(v.thrust_coefficient_in_newton_second2));
  add("vehicle.torque_coefficient_in_meters", Num(v.torque_coefficient_in_meters));
  add("vehicle.max_rotor_speed_in_radians_per_second",
      Num(v.max_rotor_speed_in_radians_per_second));
  add("vehicle.motor_time_constant_up_in_seconds", Num(v.motor_time_constant_up_in_seconds));
  add("vehicle.motor_time_constant_down_in_seconds", Num(v.motor_time_constant_down_in_seconds));
  add("vehicle.rotor_radius_in_meters", Num(v.rotor_radius_in_meters));
  add("vehicle.linear_drag_in_newton_second_per_meter",
      Num(v.linear_drag_in_newton_second_per_meter));
  add("vehicle.body_radius_in_meters", Num(v.body_radius_in_meters));
  add("vehicle.power_efficiency", Num(v.power_efficiency));
  add("vehicle.air_density_in_kg_per_m3", Num(v.air_density_in_kg_per_m3));
  const ControllerOptions& c = o.controller;
  add("controller.position_gain_per_second", Num(c.position_gain_per_second));
  add("controller.velocity_gain_per_second", Num(c.velocity_gain_per_second));
  add("controller.velocity_integral_gain_per_second2", Num(c.velocity_integral_gain_per_second2));
  add("controller.max_integral_acceleration_in_meters_per_second2",
      Num(c.max_integral_acceleration_in_meters_per_second2));
  add("controller.max_horizontal_speed_in_meters_per_second",
      Num(c.max_horizontal_speed_in_meters_per_second));
  add("controller.max_up_speed_in_meters_per_second", Num(c.max_up_speed_in_meters_per_second));
  add("controller.max_down_speed_in_meters_per_second", Num(c.max_down_speed_in_meters_per_second));
  add("controller.max_tilt_in_radians", Num(c.max_tilt_in_radians));
  add("controller.attitude_gain_per_second", Num(c.attitude_gain_per_second));
  add("controller.yaw_gain_per_second", Num(c.yaw_gain_per_second));
  add("controller.max_roll_pitch_rate_in_radians_per_second",
      Num(c.max_roll_pitch_rate_in_radians_per_second));
  add("controller.max_yaw_rate_in_radians_per_second", Num(c.max_yaw_rate_in_radians_per_second));
  add("controller.rate_gain_per_second", Num(c.rate_gain_per_second));
  const PathFollowerOptions& f = o.follower;
  add("follower.mode", std::string(EnumToString(f.mode)));
  add("follower.corner_velocity_change_in_meters_per_second",
      Num(f.corner_velocity_change_in_meters_per_second));
  add("follower.max_lead_in_meters", Num(f.max_lead_in_meters));
  add("follower.lookahead_in_meters", Num(f.lookahead_in_meters));
  add("follower.cruise_speed_in_meters_per_second", Num(f.cruise_speed_in_meters_per_second));
  add("follower.braking_acceleration_in_meters_per_second2",
      Num(f.braking_acceleration_in_meters_per_second2));
  add("follower.min_corner_speed_in_meters_per_second",
      Num(f.min_corner_speed_in_meters_per_second));
  add("follower.arrival_gain_per_second", Num(f.arrival_gain_per_second));
  add("follower.hold_distance_in_meters", Num(f.hold_distance_in_meters));
  add("follower.max_yaw_rate_in_radians_per_second", Num(f.max_yaw_rate_in_radians_per_second));
  add("follower.face_direction_of_travel", f.face_direction_of_travel ? "true" : "false");
  add("follower.blind_speed_in_meters_per_second", Num(f.blind_speed_in_meters_per_second));
  const DepthCameraOptions& cam = o.camera;
  add("camera.horizontal_fov_in_radians", Num(cam.horizontal_fov_in_radians));
  add("camera.width_in_pixels", std::to_string(cam.width_in_pixels));
  add("camera.height_in_pixels", std::to_string(cam.height_in_pixels));
  add("camera.min_range_in_meters", Num(cam.min_range_in_meters));
  add("camera.max_range_in_meters", Num(cam.max_range_in_meters));
  add("camera.rate_in_hertz", Num(cam.rate_in_hertz));
  add("camera.mount_position_in_meters", Vec(cam.mount_position_in_meters));
  add("camera.mount_pitch_in_radians", Num(cam.mount_pitch_in_radians));
  add("camera.noise_constant_in_meters", Num(cam.noise_constant_in_meters));
  add("camera.noise_quadratic_per_meter", Num(cam.noise_quadratic_per_meter));
  add("camera.noise_offset_in_meters", Num(cam.noise_offset_in_meters));
  add("camera.dropout_probability", Num(cam.dropout_probability));
  add("camera.no_return_clears", cam.no_return_clears ? "true" : "false");
  add("distance_sensor.crash_distance_in_meters", Num(o.distance_sensor.crash_distance_in_meters));
  add("wind.mean_in_meters_per_second", Vec(o.wind.mean_in_meters_per_second));
  add("wind.gust_sigma_in_meters_per_second", Num(o.wind.gust_sigma_in_meters_per_second));
  add("wind.gust_correlation_time_in_seconds", Num(o.wind.gust_correlation_time_in_seconds));
  add("scene.cylinder_segments", std::to_string(o.scene.cylinder_segments));
  add("scene.gravity_in_meters_per_second2", Num(o.scene.gravity_in_meters_per_second2));
  add("map.resolution_in_meters", Num(o.map_resolution_in_meters));
  add("map.sensor.probability_hit", Num(o.map_sensor.probability_hit));
  add("map.sensor.probability_miss", Num(o.map_sensor.probability_miss));
  add("map.sensor.clamping_min", Num(o.map_sensor.clamping_min));
  add("map.sensor.clamping_max", Num(o.map_sensor.clamping_max));
  add("map.sensor.occupancy_threshold", Num(o.map_sensor.occupancy_threshold));
  add("mission.num_goals", std::to_string(o.num_goals));
  {
    std::string goals;
    for (const Eigen::Vector3d& g : o.goals) goals += (goals.empty() ? "" : "; ") + Vec(g);
    add("mission.goals", goals.empty() ? "random" : goals);
  }
  add("mission.start", o.start ? Vec(*o.start) : "auto");
  add("mission.goal_altitude_in_meters", Num(o.goal_altitude_in_meters));
  add("mission.goal_clearance_in_meters", Num(o.goal_clearance_in_meters));
  add("mission.traverse_clearance_in_meters", Num(o.traverse_clearance_in_meters));
  add("mission.min_goal_separation_in_meters", Num(o.min_goal_separation_in_meters));
  add("mission.goal_tolerance_in_meters", Num(o.goal_tolerance_in_meters));
  add("mission.goal_timeout_in_seconds", Num(o.goal_timeout_in_seconds));
  add("mission.physics_rate_in_hertz", Num(o.physics_rate_in_hertz));
  add("mission.log_rate_in_hertz", Num(o.log_rate_in_hertz));
  add("mission.scan_yaw_rate_in_radians_per_second", Num(o.scan_yaw_rate_in_radians_per_second));
  add("mission.corridor_tolerance_in_meters", Num(o.CorridorTolerance()));
  add("mission.seed", std::to_string(o.seed));
  return d;
}

std::string BuildRevision() { return RISKPLAN_GIT_REVISION; }

}  // namespace riskplan::sim
