// riskplan navigate --world (navigate_3d.h): seeded random or given problems in a world, every
// chosen planner replanning on the same map updates; a CSV row per problem x planner with options
// and seed in the header, then the ratios against each planner's baseline.
#include "riskplan/cli/navigate_3d.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <sstream>

#include "riskplan/cli/cli_support.h"
#include "riskplan/core/io/atomic_file.h"
#include "riskplan/experiments/navigation_3d_report.h"
#include "riskplan/framework/run_info.h"
#include "riskplan/maps/world_file.h"
#include "riskplan/navigation/navigation_3d.h"
#include "riskplan/sim/random.h"

namespace riskplan::cli {
namespace {

constexpr const char* kCommand = "navigate";

bool ParsePoint(const std::string& text, const std::string& what, Point3* p, std::string* error) {
  std::vector<double> v;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ',')) {
    try {
      std::size_t used = 0;
      const double x = std::stod(item, &used);
      if (used != item.size() || !std::isfinite(x)) throw std::invalid_argument(item);
      v.push_back(x);
    } catch (const std::exception&) {
      *error = "--" + what + " '" + text + "': '" + item + "' is not a finite number";
      return false;
    }
  }
  if (v.size() != 3) {
    *error = "--" + what + " '" + text + "': give x,y,z in metres";
    return false;
  }
  *p = {v[0], v[1], v[2]};
  return true;
}

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ",") + x;
  return s;
}

}  // namespace

void RunNavigate3D(const Navigate3DArgs& a) {
  std::string error;
  maps::World world;
  if (!maps::LoadWorld(a.world, &world, &error)) Fail(kCommand, kExitBadInput, error);

  experiments::Navigation3DOptions o;
  o.planners.clear();
  const std::vector<std::string> names =
      a.planners.empty()
          ? std::vector<std::string>{"astar", "dstar-lite", "staged", "anytime-dstar"}
          : a.planners;
  for (const std::string& n : names) {
    PlannerKind p{};
    if (!PlannerFromString(n, PlannerUse::kReplan, &p, &error)) {
      Fail(kCommand, kExitBadInput, error);
    }
    if (std::find(o.planners.begin(), o.planners.end(), p) == o.planners.end()) {
      o.planners.push_back(p);
    }
  }
  // Every planner's baseline runs too; the first planner drives the agent.
  for (bool added = true; added;) {
    added = false;
    for (const PlannerKind p : o.planners) {
      const PlannerKind b = experiments::BaselineOf(p);
      if (std::find(o.planners.begin(), o.planners.end(), b) == o.planners.end()) {
        o.planners.insert(o.planners.begin(), b);
        added = true;
        break;
      }
    }
  }
  o.own_agents = a.own_agents;
  o.verify = a.verify;
  o.defer_distant_changes = a.defer_changes;
  o.max_moves = a.max_moves;
  o.octomap_resolution_in_meters = a.octomap_resolution;
  o.truth_resolution_in_meters = a.truth_resolution;
  o.camera.max_range_in_meters = a.sensor_range;
  o.camera.width_in_pixels = a.sensor_width;
  o.camera.height_in_pixels = a.sensor_height;
  o.camera.horizontal_fov_in_radians = a.fov_h * std::numbers::pi / 180.0;
  if (!o.IsValid(&error)) Fail(kCommand, kExitBadInput, error);
  const auto nav = experiments::NavigationWorld::Create(world, o, &error);
  if (!nav) Fail(kCommand, kExitBadInput, "world '" + a.world + "': " + error);
  const GridGeometry& g = nav->grid();

  std::vector<experiments::Problem3D> problems;
  if (a.start.empty() != a.goal.empty()) {
    Fail(kCommand, kExitBadInput, "give both --start and --goal, or neither (random problems)");
  }
  if (!a.start.empty()) {
    experiments::Problem3D p;
    for (const auto& [text, what, cell] : {std::tuple{a.start, std::string("start"), &p.start},
                                           std::tuple{a.goal, std::string("goal"), &p.goal}}) {
      Point3 pt;
      if (!ParsePoint(text, what, &pt, &error)) Fail(kCommand, kExitBadInput, error);
      if (!g.CellAt(pt, cell)) {
        Fail(kCommand, kExitBadInput,
             "--" + what + " " + text + " m is outside the planning grid [" +
                 FormatNumber(g.origin().x) + ", " + FormatNumber(g.origin().x + g.nx()) + ") x [" +
                 FormatNumber(g.origin().y) + ", " + FormatNumber(g.origin().y + g.ny()) + ") x [" +
                 FormatNumber(g.origin().z) + ", " +
                 FormatNumber(g.origin().z + g.nz() * g.resolution()) + ") m");
      }
      if (!nav->CheckEndpoint(*cell, "--" + what, &error)) Fail(kCommand, kExitBadInput, error);
    }
    if (!nav->CheckReachable(p, &error)) Fail(kCommand, kExitBadInput, error);
    problems.push_back(p);
  } else {
    Cell layer_cell;
    if (!g.CellAt({g.origin().x, g.origin().y, a.altitude_in_meters}, &layer_cell)) {
      Fail(kCommand, kExitBadInput,
           "--altitude " + FormatNumber(a.altitude_in_meters) + " is outside the planning grid");
    }
    problems = nav->RandomProblems(a.problems, layer_cell.z, a.min_distance_in_meters, a.seed);
    if (static_cast<int>(problems.size()) < a.problems) {
      Fail(kCommand, kExitBadInput,
           "found only " + std::to_string(problems.size()) + " of " + std::to_string(a.problems) +
               " valid start/goal pairs at least " + FormatNumber(a.min_distance_in_meters) +
               " m apart at altitude " + FormatNumber(a.altitude_in_meters) + " m");
    }
  }

  const bool to_stdout = a.out.empty() || a.out == "-";
  AtomicFileWriter writer;
  if (!to_stdout && !writer.Open(a.out, &error)) Fail(kCommand, kExitBadInput, error);
  std::ostream& out = to_stdout ? std::cout : writer.stream();
  std::vector<std::string> planner_names;
  for (PlannerKind p : o.planners) planner_names.emplace_back(EnumToString(p));
  out << experiments::RunInfoComment(experiments::CurrentRunInfo("riskplan navigate"))
      << "# command " << a.command_line << "\n"
      << "# world " << a.world << " (" << world.source << ")\n"
      << "# planning_grid " << g.nx() << " x " << g.ny() << " x " << g.nz() << " cells of "
      << g.resolution() << " m\n"
      << "# strategy " << nav->strategy().Describe() << "\n"
      << "# planners " << Join(planner_names) << " (the first drives the agent)\n"
      << "# agents "
      << (a.own_agents ? "own (one agent and map per planner)"
                       : "shared (every planner replans on the driver's map "
                         "updates and start moves)")
      << "\n"
      << "# baselines astar for dstar-lite/backward-astar/adaptive-astar/mpgaa; staged for "
         "anytime-dstar/ara\n"
      << "# anytime_schedule";
  for (double w : o.anytime.weight_schedule) out << ' ' << w;
  out << " (restart after changes ";
  if (o.anytime.restart_schedule_after_changes) {
    out << "of at least " << o.anytime.restart_min_changed_cells << " cells";
  } else {
    out << "no";
  }
  out << "; staged: every stage on the pose graph, no budget, no 2-D fallback)\n"
      << "# deferred_changes " << (o.defer_distant_changes ? "on" : "off")
      << " (dstar-lite, anytime-dstar: changed cells that stay enterable wait until the search "
         "reaches them)\n"
      << "# seed " << a.seed << "\n"
      << "# problems " << problems.size()
      << (a.start.empty()
              ? " (seeded random, layer of --altitude " + FormatNumber(a.altitude_in_meters) +
                    " m, >= " + FormatNumber(a.min_distance_in_meters) + " m apart)"
              : std::string(" (given)"))
      << "\n"
      << "# camera " << a.sensor_width << " x " << a.sensor_height << " pixels, fov "
      << FormatNumber(a.fov_h) << " deg horizontal, range " << FormatNumber(a.sensor_range)
      << " m, the flights' depth noise and dropouts (seeded); no-return rays clear nothing\n"
      << "# octomap_resolution " << FormatNumber(a.octomap_resolution) << " m, truth_resolution "
      << FormatNumber(a.truth_resolution) << " m\n"
      << "# max_moves " << a.max_moves << "\n"
      << "# verify " << (a.verify ? "true" : "false") << "\n"
      << "# time: cpu_* thread CPU of MoveStart + NotifyCellsChanged + Solve; wall_* the "
         "searches' own timers; microseconds\n"
      << "problem,start_x,start_y,start_z,goal_x,goal_y,goal_z,sensor_seed,"
      << Join(experiments::Navigation3DColumns()) << "\n";

  std::vector<experiments::PlannerAggregate> agg(o.planners.size());
  for (std::size_t i = 0; i < o.planners.size(); ++i) {
    agg[i].planner = planner_names[i];
    const PlannerKind b = experiments::BaselineOf(o.planners[i]);
    if (b != o.planners[i]) agg[i].baseline = std::string(EnumToString(b));
  }
  std::int64_t mismatches = 0;
  for (std::size_t k = 0; k < problems.size(); ++k) {
    const experiments::Problem3D& p = problems[k];
    const std::uint64_t sensor_seed = sim::Rng(a.seed + 0x9e3779b97f4a7c15ULL * (k + 1)).Next();
    const experiments::Navigation3DResult r = experiments::RunNavigation3D(*nav, p, o, sensor_seed);
    for (std::size_t i = 0; i < r.planners.size(); ++i) {
      const experiments::PlannerTrack& t = r.planners[i];
      out << k << ',' << p.start.x << ',' << p.start.y << ',' << p.start.z << ',' << p.goal.x << ','
          << p.goal.y << ',' << p.goal.z << ',' << sensor_seed << ','
          << Join(experiments::Navigation3DCells(t)) << '\n';
      if (t.outcome != NavigationOutcome::kReachedGoal) {
        std::cerr << "problem " << k << ", " << EnumToString(t.planner) << ": "
                  << EnumToString(t.outcome) << (t.message.empty() ? "" : ": " + t.message) << "\n";
      }
      experiments::PlannerAggregate& ag = agg[i];
      ++ag.problems;
      ag.reached += t.outcome == NavigationOutcome::kReachedGoal;
      for (const experiments::ReplanSample& s : t.replans) {
        ++ag.replans;
        ag.expansions += s.expansions;
        ag.heap_operations += s.heap_operations;
        ag.replan_seconds.push_back(s.cpu_seconds);
      }
      ag.mismatches += t.mismatches;
      mismatches += t.mismatches;
    }
    out.flush();
  }
  const std::string table = experiments::RatioTableText(experiments::ComputeRatios(agg));
  out << experiments::CommentLines("summary\n" + table);
  if (!to_stdout && !writer.Commit(&error)) Fail(kCommand, kExitBadInput, error);
  (to_stdout ? std::cerr : std::cout) << table;
  if (a.verify && mismatches > 0) {
    Fail(kCommand, kExitNotSolved,
         "verify: " + std::to_string(mismatches) + " replans differ from a fresh search");
  }
}

}  // namespace riskplan::cli
