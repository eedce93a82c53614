// riskplan scenarios: runs a MovingAI scenario file with one planner and writes, per scenario,
// the published optimal cost next to ours, with the search's counters (CSV, self-describing
// header), then a summary line: solved / total, the largest |cost - optimal|, expansions per
// second and the re-openings of closed vertices (0 where the heuristic is consistent).
//
// One Planner serves every scenario: its search state is reset lazily between queries, so the
// expansions/s figure is the search's, not the allocator's. Time is the sum of the searches' own
// timers (SearchSummary::time_in_seconds), excluding file reading and CSV formatting.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>
#include <string>

#include "riskplan/cli/cli_support.h"
#include "riskplan/cli/commands.h"
#include "riskplan/core/io/atomic_file.h"
#include "riskplan/core/io/map_file.h"
#include "riskplan/core/io/movingai.h"
#include "riskplan/framework/run_info.h"
#include "riskplan/planners/dense_risk_map.h"
#include "riskplan/planners/planner.h"

namespace riskplan::cli {
namespace {

constexpr const char* kCommand = "scenarios";

struct ScenariosArgs {
  std::string map;
  std::string scen;
  std::string planner = "astar";
  int connectivity = 0;  // 0: 8 for 2-D files, 26 for 3-D files
  int limit = 0;         // 0: all
  double alpha = 1.0;
  std::string out;  // empty or "-": standard output
  bool check = false;
};

std::string SizeText(const GridGeometry& g) {
  return std::to_string(g.nx()) + " x " + std::to_string(g.ny()) + " x " + std::to_string(g.nz());
}

void Run(const ScenariosArgs& a) {
  CheckOutputsAreNotInputs(kCommand, {{"--out", a.out}}, {{"--map", a.map}, {"--scen", a.scen}});
  std::string error;
  VoxelGrid grid;
  MapFormat format;
  if (!LoadMap(a.map, &grid, &format, &error)) Fail(kCommand, kExitBadInput, error);
  MovingAiScenarioFile scen;
  if (!LoadMovingAiScenarios(a.scen, &scen, &error)) Fail(kCommand, kExitBadInput, error);
  const GridGeometry geometry = grid.geometry();
  if (scen.dimensions == 2 && geometry.nz() != 1) {
    Fail(kCommand, kExitBadInput,
         a.scen + ": a 2-D scenario file, but the map " + a.map + " has " +
             std::to_string(geometry.nz()) + " layers (" + SizeText(geometry) + ")");
  }
  if (!CheckScenariosFitMap(scen, a.scen, geometry, &error)) Fail(kCommand, kExitBadInput, error);

  PlannerOptions po;
  po.planner = EnumOf<PlannerKind>(a.planner);
  po.cost = CostModelOptions::Distance();
  po.search.heuristic_weight = a.alpha;
  int connectivity = a.connectivity;
  if (scen.dimensions == 2) {
    if (connectivity == 0) connectivity = 8;
    if (connectivity != 8) {
      Fail(kCommand, kExitBadInput,
           "--connectivity " + std::to_string(connectivity) +
               ": 2-D maps are searched 8-connected (the benchmark's model); use 8 or omit it");
    }
    po.graph = GraphKind::k2D;
    po.layer = 0;
  } else {
    if (connectivity == 0) connectivity = 26;
    if (!EnumFromString(std::to_string(connectivity), &po.connectivity, &error, "connectivity")) {
      Fail(kCommand, kExitBadInput, "--connectivity: " + error + " for 3-D maps");
    }
    po.graph = GraphKind::kCell;
  }
  if (!po.IsValid(&error)) {
    Fail(kCommand, kExitBadInput,
         std::string(error.find("heuristic_weight") == 0 ? "--alpha: " : "") + error);
  }

  const std::size_t total =
      a.limit > 0 ? std::min<std::size_t>(static_cast<std::size_t>(a.limit), scen.scenarios.size())
                  : scen.scenarios.size();

  const DenseRiskMap map(std::move(grid), RiskModelOptions{});
  Planner<DenseRiskMap> planner(map, po);

  const bool to_stdout = a.out.empty() || a.out == "-";
  AtomicFileWriter writer;
  if (!to_stdout && !writer.Open(a.out, &error)) Fail(kCommand, kExitBadInput, error);
  std::ostream& out = to_stdout ? std::cout : writer.stream();

  out << experiments::RunInfoComment(experiments::CurrentRunInfo("riskplan scenarios")) << "# map "
      << a.map << "\n"
      << "# map_format " << EnumToString(format) << "\n"
      << "# map_size " << SizeText(geometry) << "\n"
      << "# scen " << a.scen << "\n"
      << "# scen_dimensions " << scen.dimensions << "\n"
      << "# scen_map_name " << scen.map_name << "\n"
      << "# scenarios_in_file " << scen.scenarios.size() << "\n"
      << "# planner " << a.planner << "\n"
      << "# graph " << EnumToString(po.graph) << "\n"
      << "# connectivity " << connectivity << "\n"
      << "# alpha " << FormatNumber(a.alpha) << "\n"
      << "# limit " << a.limit << " (0: all)\n"
      << "# out " << (to_stdout ? "-" : a.out) << "\n"
      << "# check " << (a.check ? "true" : "false") << "\n"
      << "# cost_model distance: c_h = c_u = c_d = 1 per m, lambda 0, no turn costs, "
         "max_cell_risk 0.5\n"
      << "# risk_model default: p_n 0, height prior zero (all cells known: free 0, blocked 1)\n"
      << "# within_tolerance: |cost - optimal| <= half a unit of optimal's last printed digit "
         "+ 1e-9 * optimal\n"
      << "index,line,start_x,start_y,start_z,goal_x,goal_y,goal_z,optimal,cost,abs_error,"
         "within_tolerance,status,expansions,generated,time_us\n";

  std::size_t solved = 0, within = 0;
  double max_error = 0.0, seconds = 0.0;
  std::int64_t expansions = 0, reopened = 0;
  for (std::size_t i = 0; i < total; ++i) {
    const MovingAiScenario& s = scen.scenarios[i];
    const SearchSummary r = planner.Solve(SearchQuery{s.start, kAnyHeading, s.goal});
    expansions += r.expansions;
    reopened += r.reopened;
    seconds += r.time_in_seconds;
    const double abs_error = std::abs(r.cost - s.optimal);
    const bool ok = r.solved() && abs_error <= s.optimal_tolerance + 1e-9 * s.optimal;
    if (r.solved()) {
      ++solved;
      max_error = std::max(max_error, abs_error);
    }
    within += ok;
    out << i << ',' << s.line << ',' << s.start.x << ',' << s.start.y << ',' << s.start.z << ','
        << s.goal.x << ',' << s.goal.y << ',' << s.goal.z << ',' << FormatNumber(s.optimal) << ','
        << (r.solved() ? FormatNumber(r.cost) : "") << ','
        << (r.solved() ? FormatNumber(abs_error) : "") << ',' << (ok ? 1 : 0) << ','
        << EnumToString(r.status) << ',' << r.expansions << ',' << r.generated << ','
        << FormatNumber(std::round(r.time_in_seconds * 1e9) / 1e3) << '\n';
    out.flush();  // a killed run keeps the rows it finished (in the temporary, see atomic_file.h)
  }

  std::ostringstream summary;
  summary << "solved " << solved << "/" << total << ", max |cost - optimal| "
          << FormatNumber(max_error) << ", within printed precision " << within << "/" << total
          << ", " << expansions << " expansions in " << seconds * 1e3
          << " ms of search = " << (seconds > 0.0 ? expansions / seconds / 1e6 : 0.0)
          << " M expansions/s, " << reopened << " re-openings";
  out << "# summary " << summary.str() << "\n";
  if (!to_stdout && !writer.Commit(&error)) Fail(kCommand, kExitBadInput, error);
  (to_stdout ? std::cerr : std::cout) << summary.str() << std::endl;
  if (a.check && within != total) {
    Fail(kCommand, kExitNotSolved,
         "check failed: " + std::to_string(total - within) + " of " + std::to_string(total) +
             " scenarios not solved within the published optimal cost's precision");
  }
}

}  // namespace

void RegisterScenariosCommand(CLI::App& app) {
  auto args = std::make_shared<ScenariosArgs>();
  CLI::App* sub = app.add_subcommand(
      "scenarios",
      "Run a MovingAI scenario file (2-D .map.scen or 3-D .3dmap.3dscen, told apart by their "
      "content) with unit distance costs and no risk, and write per scenario the published "
      "optimal cost and ours as CSV (index = position among the scenario lines, from 0); then "
      "print: solved/total, max |cost - optimal|, expansions per second, re-openings.");
  sub->add_option("--map", args->map,
                  "Map file: MovingAI 2-D (.map) or 3-D (.3dmap), 1 m cells, or riskplan .voxmap; "
                  "the format is recognised by the first line")
      ->required();
  sub->add_option("--scen", args->scen, "MovingAI scenario file for that map")->required();
  sub->add_option("--planner", args->planner, "Planner")
      ->check(PlannerValidator(PlannerUse::kOneShot));
  sub->add_option("--connectivity", args->connectivity,
                  "Moves per cell: 8 for 2-D maps (the only choice); 6, 10, 18 or 26 for 3-D maps. "
                  "0: 8 for 2-D, 26 for 3-D");
  sub->add_option("--limit", args->limit, "Run only the first N scenarios (0: all)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--alpha", args->alpha,
                  "Heuristic weight for weighted-astar / bidirectional (>= 1; 1 = exact)");
  sub->add_option("--out", args->out,
                  "CSV file, written to a temporary and renamed when the run completes (no file "
                  "on failure); '-' or empty: standard output, the summary then goes to stderr");
  sub->add_flag("--check", args->check,
                "Exit with status 1 unless every scenario is solved within the published "
                "optimal cost's printed precision");
  sub->callback([args] { Run(*args); });
}

}  // namespace riskplan::cli
