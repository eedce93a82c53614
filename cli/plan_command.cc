// riskplan plan: one query on a map file with a chosen graph, cost model, risk model and planner;
// prints the SearchSummary's FullReport and optionally writes the path's cells as CSV.
//
// Options are assembled into PlannerOptions / RiskModelOptions and checked by their IsValid, so
// the CLI accepts exactly what the library accepts; a rejected value is reported with the flag
// and the field it sets ("--c-h (horizontal_cost_per_meter = -1 must be finite and >= 0)").
#include <array>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <utility>

#include "riskplan/cli/cli_support.h"
#include "riskplan/cli/commands.h"
#include "riskplan/cli/plan_octomap.h"
#include "riskplan/core/io/atomic_file.h"
#include "riskplan/framework/run_info.h"
#include "riskplan/planners/dense_risk_map.h"
#include "riskplan/planners/planner.h"
#include "riskplan/planners/presets.h"

namespace riskplan::cli {
namespace {

constexpr const char* kCommand = "plan";

struct PlanArgs {
  std::string map;
  PlanInputArgs input;  // start, goal, cell size, risk preset, waypoints (plan_octomap.h)
  std::string graph = "auto";
  int connectivity = 26;
  std::string planner = "astar";
  double alpha = 1.0;
  bool risk_heuristic = false;
  std::string cost = "distance";
  // Overrides of the cost preset; applied only when given.
  double c_h = 0, c_u = 0, c_d = 0, lambda = 0, max_cell_risk = 0;
  double turn45 = 0, turn90 = 0, turn135 = 0, turn180 = 0, turn_switch = 0;
  CLI::Option* o_c_h = nullptr;
  CLI::Option* o_c_u = nullptr;
  CLI::Option* o_c_d = nullptr;
  CLI::Option* o_lambda = nullptr;
  CLI::Option* o_max_cell_risk = nullptr;
  CLI::Option* o_turn45 = nullptr;
  CLI::Option* o_turn90 = nullptr;
  CLI::Option* o_turn135 = nullptr;
  CLI::Option* o_turn180 = nullptr;
  CLI::Option* o_turn_switch = nullptr;
  double p_n = 0.0;
  std::string neighbourhood = "6";
  double robot_radius = 0.5;
  std::string height_prior = "zero";
  bool ground_occupied = false;
  // Overrides of the risk preset; applied only when given.
  CLI::Option* o_p_n = nullptr;
  CLI::Option* o_neighbourhood = nullptr;
  CLI::Option* o_robot_radius = nullptr;
  CLI::Option* o_height_prior = nullptr;
  CLI::Option* o_ground_occupied = nullptr;
  std::int64_t max_expansions = 0;
  double max_time = 0.0;
  std::string out;
};

// The flag that sets each field an IsValid message can name.
constexpr std::array<std::pair<const char*, const char*>, 19> kFlagOfField{{
    {"horizontal_cost_per_meter", "--c-h"},
    {"up_cost_per_meter", "--c-u"},
    {"down_cost_per_meter", "--c-d"},
    {"distance costs", "--c-h / --c-u / --c-d"},
    {"risk_weight", "--lambda"},
    {"max_cell_risk", "--max-cell-risk"},
    {"turn.deg45", "--turn-45"},
    {"turn.deg90", "--turn-90"},
    {"turn.deg135", "--turn-135"},
    {"turn.deg180", "--turn-180"},
    {"turn.vertical_switch", "--turn-switch"},
    {"heuristic_weight", "--alpha"},
    {"stop.max_expansions", "--max-expansions"},
    {"stop.max_time_in_seconds", "--max-time"},
    {"max_total_expansions", "--max-expansions"},
    {"max_time_in_seconds", "--max-time"},
    {"neighbour_risk", "--p-n"},
    {"robot_radius_in_meters", "--robot-radius"},
    {"layer", "--start (its z is the 2-D layer)"},
}};

[[noreturn]] void FailInvalid(const std::string& error) {
  for (const auto& [field, flag] : kFlagOfField) {
    if (error.rfind(field, 0) == 0) Fail(kCommand, kExitBadInput, std::string(flag) + ": " + error);
  }
  Fail(kCommand, kExitBadInput, "invalid option: " + error);
}

void Override(const CLI::Option* given, double value, double* field) {
  if (given != nullptr && given->count() > 0) *field = value;
}

void Run(const PlanArgs& a) {
  CheckOutputsAreNotInputs(kCommand, {{"--out", a.out}}, {{"--map", a.map}});
  std::string error;
  PlannerOptions po;
  po.planner = EnumOf<PlannerKind>(a.planner);
  CostModelFromPresetName(a.cost, &po.cost, nullptr);  // --cost is checked by IsMember
  Override(a.o_c_h, a.c_h, &po.cost.horizontal_cost_per_meter);
  Override(a.o_c_u, a.c_u, &po.cost.up_cost_per_meter);
  Override(a.o_c_d, a.c_d, &po.cost.down_cost_per_meter);
  Override(a.o_lambda, a.lambda, &po.cost.risk_weight);
  Override(a.o_max_cell_risk, a.max_cell_risk, &po.cost.max_cell_risk);
  Override(a.o_turn45, a.turn45, &po.cost.turn.deg45);
  Override(a.o_turn90, a.turn90, &po.cost.turn.deg90);
  Override(a.o_turn135, a.turn135, &po.cost.turn.deg135);
  Override(a.o_turn180, a.turn180, &po.cost.turn.deg180);
  Override(a.o_turn_switch, a.turn_switch, &po.cost.turn.vertical_switch);
  po.search.heuristic_weight = a.alpha;
  po.search.risk_heuristic = a.risk_heuristic;
  po.search.stop.max_expansions = a.max_expansions;
  po.search.stop.max_time_in_seconds = a.max_time;
  po.pipeline.max_total_expansions = a.max_expansions;
  po.pipeline.max_time_in_seconds = a.max_time;
  po.pipeline.risk_heuristic = a.risk_heuristic;
  po.connectivity = EnumOf<Connectivity>(std::to_string(a.connectivity));

  RiskModelOptions risk = RiskPresetOrFail(kCommand, a.input);
  Override(a.o_p_n, a.p_n, &risk.neighbour_risk);
  if (a.o_neighbourhood->count() > 0) risk.neighbourhood = EnumOf<Neighbourhood>(a.neighbourhood);
  Override(a.o_robot_radius, a.robot_radius, &risk.robot_radius_in_meters);
  if (a.o_ground_occupied->count() > 0) risk.ground_is_occupied = a.ground_occupied;
  if (a.o_height_prior->count() > 0 &&
      !HeightPrior::FromPresetName(a.height_prior, &risk.height_prior, &error)) {
    Fail(kCommand, kExitBadInput, "--height-prior: " + error);
  }
  if (!risk.IsValid(&error)) FailInvalid(error);

  // Options first: a bad value is reported without waiting for a large map to load.
  po.graph = a.graph == "auto" ? GraphKind::kCell : EnumOf<GraphKind>(a.graph);
  if (!po.IsValid(&error)) FailInvalid(error);

  PlanEndpoints endpoints;
  maps::PlanningInput input = LoadPlanInput(kCommand, a.map, a.input, &endpoints);
  const Cell start = endpoints.start, goal = endpoints.goal;
  const GridGeometry geometry = input.grid.geometry();
  if (a.graph == "auto") po.graph = geometry.nz() == 1 ? GraphKind::k2D : GraphKind::kCell;
  if (po.graph == GraphKind::k2D) {
    if (start.z != goal.z) {
      Fail(kCommand, kExitBadInput,
           "--graph 2d plans in one layer, but --start z = " + std::to_string(start.z) +
               " and --goal z = " + std::to_string(goal.z) + " differ");
    }
    po.layer = start.z;
    if (!geometry.Contains(start)) {
      // The 2-D graph would call it "outside the 2d graph"; name the map's bounds instead.
      Fail(kCommand, kExitNotSolved,
           "invalid-start: start " + ToString(start) + " is outside the map (" +
               std::to_string(geometry.nx()) + " x " + std::to_string(geometry.ny()) + " x " +
               std::to_string(geometry.nz()) + " cells)");
    }
  }
  if (!po.IsValid(&error)) FailInvalid(error);
  if (!po.FitsMap(geometry, &error)) {
    Fail(kCommand, kExitBadInput, a.map + ": " + error + "; use --graph cell or a smaller map");
  }

  const DenseRiskMap map(std::move(input.grid), risk);
  Planner<DenseRiskMap> planner(map, po);
  const SearchSummary s = planner.Solve(SearchQuery{start, kAnyHeading, goal});

  std::cout << "riskplan plan: " << a.map << " (" << input.description << ", " << geometry.nx()
            << " x " << geometry.ny() << " x " << geometry.nz() << " cells of "
            << geometry.resolution() << " m), planner " << a.planner << ", graph "
            << EnumToString(po.graph);
  if (po.graph == GraphKind::kCell) std::cout << " " << a.connectivity << "-connected";
  std::cout << ", " << ToString(start) << " -> " << ToString(goal) << "\n" << s.FullReport();
  std::cout.flush();
  if (!s.solved()) {
    Fail(kCommand, kExitNotSolved,
         std::string(EnumToString(s.status)) + (s.message.empty() ? "" : ": " + s.message));
  }
  if (a.out.empty() && a.input.waypoints.empty()) return;

  std::ostringstream header;
  header << experiments::RunInfoComment(experiments::CurrentRunInfo("riskplan plan")) << "# map "
         << a.map << " (" << input.description << ")\n"
         << "# planner " << a.planner << ", graph " << EnumToString(po.graph) << ", connectivity "
         << a.connectivity << ", alpha " << FormatNumber(a.alpha) << "\n"
         << "# cost " << a.cost << ": c_h " << FormatNumber(po.cost.horizontal_cost_per_meter)
         << ", c_u " << FormatNumber(po.cost.up_cost_per_meter) << ", c_d "
         << FormatNumber(po.cost.down_cost_per_meter) << ", lambda "
         << FormatNumber(po.cost.risk_weight) << ", max_cell_risk "
         << FormatNumber(po.cost.max_cell_risk) << ", turns " << FormatNumber(po.cost.turn.deg45)
         << " " << FormatNumber(po.cost.turn.deg90) << " " << FormatNumber(po.cost.turn.deg135)
         << " " << FormatNumber(po.cost.turn.deg180) << " switch "
         << FormatNumber(po.cost.turn.vertical_switch) << "\n"
         << "# risk " << a.input.risk_preset << ": p_n " << FormatNumber(risk.neighbour_risk)
         << ", neighbourhood " << EnumToString(risk.neighbourhood) << ", height_prior "
         << (a.o_height_prior->count() > 0 ? a.height_prior : "from --risk-preset")
         << ", ground_occupied " << (risk.ground_is_occupied ? "true" : "false") << "\n"
         << experiments::CommentLines(s.FullReport());
  WriteWaypoints(kCommand, a.input, header.str(), geometry, s.path);
  if (a.out.empty()) return;

  AtomicFileWriter writer;
  if (!writer.Open(a.out, &error)) Fail(kCommand, kExitBadInput, error);
  std::ostream& out = writer.stream();
  out << header.str() << "step,x,y,z,center_x_m,center_y_m,center_z_m,risk\n";
  for (std::size_t i = 0; i < s.path.size(); ++i) {
    const Cell& c = s.path[i];
    const Point3 p = geometry.Center(c);
    out << i << ',' << c.x << ',' << c.y << ',' << c.z << ',' << FormatNumber(p.x) << ','
        << FormatNumber(p.y) << ',' << FormatNumber(p.z) << ','
        << FormatNumber(map.Risk(geometry.Id(c))) << '\n';
  }
  if (!writer.Commit(&error)) Fail(kCommand, kExitBadInput, error);
}

}  // namespace

void RegisterPlanCommand(CLI::App& app) {
  auto a = std::make_shared<PlanArgs>();
  CLI::App* sub = app.add_subcommand(
      "plan",
      "Plan one query on a map (MovingAI .map / .3dmap, riskplan .voxmap, OctoMap .bt / .ot, "
      "or a world) and print the search summary with the path's cost breakdown. Costs are per "
      "metre of path; lambda is the cost of one expected failure. Exit status 1 when no path "
      "is returned.");
  sub->add_option("--map", a->map,
                  "Map file (its format is recognised by its first line), a world file (.yaml) "
                  "or a built-in world (default, two-houses)")
      ->required();
  AddPlanInputOptions(sub, &a->input);
  sub->add_option("--graph", a->graph,
                  "Graph: 2d (one layer, 8-connected, the start's z), cell (3-D cells), pose "
                  "(cell x 10 headings, prices turns); auto: 2d for one-layer maps, else cell")
      ->check(CLI::IsMember({"auto", "2d", "cell", "pose"}));
  sub->add_option("--connectivity", a->connectivity, "Cell graph moves per cell")
      ->check(EnumValidator<Connectivity>("connectivity"));
  sub->add_option("--planner", a->planner, "Planner")
      ->check(PlannerValidator(PlannerUse::kOneShot));
  sub->add_option("--alpha", a->alpha,
                  "Heuristic weight alpha (eq. 5.9) for weighted-astar / bidirectional; >= 1");
  sub->add_flag("--risk-heuristic", a->risk_heuristic,
                "Add the risk heuristic of eq. 5.8 (not admissible: the result becomes heuristic)");
  sub->add_option("--cost", a->cost,
                  "Cost preset: distance (unit costs, no risk or turn costs, max cell risk 0.5) or "
                  "reference (PX4 global_planner: c_u 5, c_d 1, lambda 500, quadratic turns with "
                  "180 deg = 20, max cell risk 0.2); the flags below override single values")
      ->check(CLI::IsMember({"distance", "reference"}));
  a->o_c_h = sub->add_option("--c-h", a->c_h, "c_h: cost per horizontal metre (> 0)");
  a->o_c_u = sub->add_option("--c-u", a->c_u, "c_u: cost per metre climbed (> 0)");
  a->o_c_d = sub->add_option("--c-d", a->c_d, "c_d: cost per metre descended (> 0)");
  a->o_lambda = sub->add_option("--lambda", a->lambda,
                                "lambda: cost of one expected failure, in cost units (>= 0)");
  a->o_max_cell_risk = sub->add_option("--max-cell-risk", a->max_cell_risk,
                                       "Cells of higher risk are never entered (>= 0)");
  a->o_turn45 = sub->add_option("--turn-45", a->turn45, "Cost of a 45 degree turn (>= 0)");
  a->o_turn90 = sub->add_option("--turn-90", a->turn90, "Cost of a 90 degree turn (>= 0)");
  a->o_turn135 = sub->add_option("--turn-135", a->turn135, "Cost of a 135 degree turn (>= 0)");
  a->o_turn180 = sub->add_option("--turn-180", a->turn180,
                                 "Cost of a 180 degree turn, also up <-> down (>= 0)");
  a->o_turn_switch =
      sub->add_option("--turn-switch", a->turn_switch,
                      "Cost of a switch between horizontal and vertical motion (>= 0)");
  for (CLI::Option* o : {a->o_c_h, a->o_c_u, a->o_c_d, a->o_lambda, a->o_max_cell_risk, a->o_turn45,
                         a->o_turn90, a->o_turn135, a->o_turn180, a->o_turn_switch}) {
    o->default_str("from --cost");
  }
  a->o_p_n = sub->add_option(
      "--p-n", a->p_n,
      "p_n: neighbourhood risk weight, times the summed occupancy of adjacent cells (>= 0)");
  a->o_neighbourhood =
      sub->add_option("--neighbourhood", a->neighbourhood, "Cells adjacent for p_n")
          ->check(EnumValidator<Neighbourhood>("neighbourhood"));
  a->o_robot_radius =
      sub->add_option("--robot-radius", a->robot_radius,
                      "Radius in metres of the ball neighbourhood (> 0, at most 10)");
  a->o_height_prior =
      sub->add_option("--height-prior", a->height_prior,
                      "Risk of never-observed cells by altitude: zero, thesis (fig. 5.1: 0.5 below "
                      "10 m, 0.2 above) or reference (PX4 global_planner's table)")
          ->check(CLI::IsMember({"zero", "thesis", "reference"}));
  a->o_ground_occupied =
      sub->add_flag("--ground-occupied", a->ground_occupied,
                    "Cells below the map count as occupied neighbours (for p_n)");
  sub->add_option("--max-expansions", a->max_expansions, "Expansion budget (0: no limit)");
  sub->add_option("--max-time", a->max_time, "Time budget in seconds (0: no limit)");
  sub->add_option("--out", a->out,
                  "CSV of the path's cells (written to a temporary and renamed; only if a path "
                  "is found)");
  sub->callback([a] { Run(*a); });
}

}  // namespace riskplan::cli
