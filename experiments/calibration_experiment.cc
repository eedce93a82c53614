// `riskplan experiment calibration`: closing the loop of the risk-model
// calibration. Training missions are flown with the strategy's default p_n and height prior, their
// traversals are fitted (calibration/risk_fit.h, model default), and held-out missions (other
// seeds) are flown twice each, with the defaults and with the fitted parameters, so the before /
// after comparison is paired (same goals, same gusts, same camera noise).
//
// Runs and shards. Run r is one mission seed (ctx.RunSeed(r)). The fit needs every training
// mission, so the phases are:
//   --phase all       runs 0 .. train-missions-1 train, the rest evaluate; the fit happens in the
//                     process between them, so it needs the whole experiment in one shard;
//   --phase train     every run is a training mission; shardable; the summary fits the merged
//                     traversals and writes DIR/fitted.yaml (the `riskplan calibrate` format);
//   --phase evaluate  every run is a held-out mission pair, the fitted side reading
//                     --fitted-params FILE (e.g. the train phase's fitted.yaml); shardable; use a
//                     different --seed than the training so the missions are held out.
// Each run depends only on its seed, the parameters and (evaluate) the fitted file, so shards
// never change a run. The summary reads only the CSV tables: it refits the training traversals
// (the same records give the same fit) for the intervals, the model comparison and the
// reliability table and plot.
#include <chrono>
#include <cmath>
#include <optional>

#include "calibration/risk_params_io.h"
#include "experiments/calibration_loop.h"
#include "experiments/experiment_list.h"
#include "maps/world_file.h"

namespace riskplan::experiments {
namespace {

namespace cal = riskplan::calibration;

const std::vector<Column>& MissionColumns() {
  static const std::vector<Column> c{{"phase"},
                                     {"params"},
                                     {"mission_seed"},
                                     {"strategy"},
                                     {"goals"},
                                     {"goals_attempted"},
                                     {"goals_reached"},
                                     {"goals_timed_out"},
                                     {"crashed"},
                                     {"crash_cause"},
                                     {"simulated_time_s"},
                                     {"energy_j"},
                                     {"distance_m"},
                                     {"reached_time_s"},
                                     {"reached_energy_j"},
                                     {"reached_distance_m"},
                                     {"traversals"},
                                     {"unknown_traversals"},
                                     {"neighbour_risk"},
                                     {"height_prior"},
                                     {"wall_time_s", true}};
  return c;
}

const std::vector<Column>& GoalColumns() {
  static const std::vector<Column> c{{"phase"},    {"params"},     {"mission_seed"},
                                     {"goal"},     {"outcome"},    {"time_s"},
                                     {"energy_j"}, {"distance_m"}, {"straight_distance_m"}};
  return c;
}

const std::vector<Column>& TraversalColumns() {
  static const std::vector<Column> c{{"phase"},      {"params"},        {"mission_seed"},
                                     {"occupancy"},  {"neighbourhood"}, {"unknown"},
                                     {"altitude_m"}, {"crashed"}};
  return c;
}

const std::vector<Column>& FitColumns() {
  static const std::vector<Column> c{{"model"},          {"parameter"}, {"status"},   {"estimate"},
                                     {"standard_error"}, {"lower_95"},  {"upper_95"}, {"method"},
                                     {"used_value"},     {"note"}};
  return c;
}

struct Setup {
  std::string phase;
  int train_missions = 0;
  LoopSettings settings;
  std::vector<double> bands;
  bool upper_limits = false;
  cal::RiskFitModel model = cal::RiskFitModel::kPlanner;  // whose p_n and prior the planner gets
  double prior_log_sd = 1.0;
  RiskModelOptions defaults;  // the strategy's risk options: its hand-set p_n and prior
  maps::World world;
};

Setup ReadSetup(ExperimentContext& ctx) {
  Setup s;
  s.phase = ctx.String("phase");
  if (s.phase != "all" && s.phase != "train" && s.phase != "evaluate") {
    throw ExperimentError("--phase: '" + s.phase + "' is not one of all, train, evaluate");
  }
  s.train_missions = static_cast<int>(ctx.Int("train-missions"));
  if (ctx.quick() && ctx.options().parameters.count("train-missions") == 0) s.train_missions = 3;
  if (s.phase == "all") {
    if (s.train_missions < 1 || s.train_missions >= ctx.runs()) {
      throw ExperimentError("--train-missions: " + std::to_string(s.train_missions) +
                            " must be in [1, runs - 1] (runs " + std::to_string(ctx.runs()) +
                            "): phase all flies train-missions training runs, the rest held out");
    }
    if (ctx.options().shard_count != 1) {
      throw ExperimentError(
          "--phase all fits between training and evaluation inside one process and cannot be "
          "sharded: shard --phase train, merge, then shard --phase evaluate --fitted-params "
          "TRAIN_DIR/fitted.yaml with another --seed");
    }
  }
  if (!EnumFromString(ctx.String("strategy"), &s.settings.strategy, nullptr)) {
    throw ExperimentError("--strategy: '" + ctx.String("strategy") + "' is not one of " +
                          "2d, 3d, risk, prior, smooth");
  }
  if (s.settings.strategy == sim::Strategy::k2D || s.settings.strategy == sim::Strategy::k3D) {
    throw ExperimentError("--strategy: '" + ctx.String("strategy") +
                          "' uses no risk model, so calibration cannot change it (use risk, "
                          "prior or smooth)");
  }
  s.settings.goals = static_cast<int>(ctx.Int("goals"));
  if (ctx.quick() && ctx.options().parameters.count("goals") == 0) s.settings.goals = 1;
  if (s.settings.goals < 1) throw ExperimentError("--goals must be >= 1");
  s.settings.cruise_speed_in_meters_per_second = ctx.Double("cruise-speed");
  s.settings.gust_sigma_in_meters_per_second = ctx.Double("gusts");
  s.settings.goal_timeout_in_seconds = ctx.Double("goal-timeout");
  s.bands = ParseBands(ctx.String("bands"), "bands");
  const std::string use = ctx.String("use");
  if (use != "estimate" && use != "upper-limit") {
    throw ExperimentError("--use: '" + use + "' is not one of estimate, upper-limit");
  }
  s.upper_limits = use == "upper-limit";
  if (!EnumFromString(ctx.String("model"), &s.model, nullptr) ||
      s.model == cal::RiskFitModel::kLogistic) {
    throw ExperimentError("--model: '" + ctx.String("model") +
                          "' is not one of planner, default, scaled (logistic has no planner "
                          "form)");
  }
  s.prior_log_sd = ctx.Double("prior-log-sd");
  if (!(s.prior_log_sd >= 0.0 && std::isfinite(s.prior_log_sd))) {
    throw ExperimentError("--prior-log-sd must be finite and >= 0");
  }
  // The risk options the strategy flies (risk: the prior averaged over altitude).
  s.defaults = StrategyRiskOptions(s.settings);
  std::string error;
  if (!maps::LoadWorld(ctx.String("world"), &s.world, &error)) {
    throw ExperimentError("--world: " + error);
  }
  return s;
}

// Mission seeds: training mission k flies RunSeed(k); held-out mission k flies a salted
// RunSeed(k), so a train and an evaluate phase with the same --seed never share a mission, and
// phase all (held-out k = run - train-missions) flies the same missions as the two phases.
std::uint64_t MissionSeed(const ExperimentContext& ctx, int index, bool train) {
  std::uint64_t z = ctx.RunSeed(index);
  if (train) return z;
  z += 0x9e3779b97f4a7c15ULL ^ 0x6576616c75617465ULL;  // "evaluate"
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

void FlyAndRecord(ExperimentContext& ctx, const Setup& s, int run, std::uint64_t seed,
                  const std::string& phase, const std::string& params,
                  const RiskModelOptions* risk) {
  const auto start = std::chrono::steady_clock::now();
  const sim::MissionOptions options = LoopMissionOptions(s.settings, seed, risk);
  const LoopMission m = FlyLoopMission(s.world, options, run);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string seed_cell = std::to_string(seed);
  std::int64_t unknown = 0;
  for (const cal::TraversalRecord& r : m.records) unknown += r.unknown ? 1 : 0;
  const sim::StrategyParameters& sp = options.strategy_parameters;
  AddRunRow(
      ctx.table("missions", MissionColumns()), run,
      {phase,
       params,
       seed_cell,
       ctx.String("strategy"),
       Table::Cell(s.settings.goals),
       Table::Cell(m.goals_attempted),
       Table::Cell(m.summary.goals_reached),
       Table::Cell(m.summary.goals_timed_out),
       Table::Cell(m.summary.crashes > 0 ? 1 : 0),
       Table::Cell(m.summary.crash_cause.empty() ? "none" : m.summary.crash_cause),
       Table::Cell(m.summary.simulated_time_in_seconds),
       Table::Cell(m.summary.energy_in_joules),
       Table::Cell(m.summary.distance_flown_in_meters),
       Table::Cell(m.reached_time_in_seconds),
       Table::Cell(m.reached_energy_in_joules),
       Table::Cell(m.reached_distance_in_meters),
       Table::Cell(static_cast<std::int64_t>(m.records.size())),
       Table::Cell(unknown),
       Table::Cell(sp.neighbour_risk),
       Table::Cell(s.settings.strategy == sim::Strategy::kRisk ? std::string("none (strategy risk)")
                                                               : DescribePrior(sp.height_prior)),
       Table::Cell(wall)});
  Table& goals = ctx.table("goals", GoalColumns());
  for (const sim::GoalSummary& g : m.summary.goals) {
    AddRunRow(
        goals, run,
        {phase, params, seed_cell, Table::Cell(g.index),
         Table::Cell(std::string(EnumToString(g.outcome))),
         Table::Cell(g.traversal_time_in_seconds), Table::Cell(g.energy_in_joules),
         Table::Cell(g.distance_flown_in_meters), Table::Cell(g.straight_distance_in_meters)});
  }
  Table& traversals = ctx.table("traversals", TraversalColumns());
  for (const cal::TraversalRecord& r : m.records) {
    AddRunRow(traversals, run,
              {phase, params, seed_cell, Table::Cell(r.occupancy), Table::Cell(r.neighbourhood),
               Table::Cell(r.unknown ? 1 : 0), Table::Cell(r.altitude_in_meters),
               Table::Cell(r.crashed ? 1 : 0)});
  }
}

// The fit of phase all, from the training runs just flown; its rows go to the `fit` table.
std::optional<RiskModelOptions> FitTraining(ExperimentContext& ctx, const Setup& s, int run) {
  std::vector<cal::TraversalRecord> records;
  for (const auto& row : ctx.table("traversals", TraversalColumns()).rows()) {
    if (row[1] != "train") continue;
    cal::TraversalRecord r;
    r.flight = std::stoll(row[0]);
    r.occupancy = std::stod(row[4]);
    r.neighbourhood = std::stod(row[5]);
    r.unknown = row[6] == "1";
    r.altitude_in_meters = std::stod(row[7]);
    r.crashed = row[8] == "1";
    records.push_back(r);
  }
  cal::FitOptions options;
  options.band_min_altitude_in_meters = s.bands;
  options.model = s.model;
  options.planner_form = s.defaults;
  options.prior_log_sd = s.prior_log_sd;
  options.min_crashes = 5;
  const cal::FitSummary fit = cal::FitRiskModel(records, options);
  RiskModelOptions fitted;
  std::vector<std::string> notes;
  std::string error;
  const bool usable = FittedRiskOptions(fit, s.defaults, s.upper_limits, &fitted, &notes, &error);
  Table& table = ctx.table("fit", FitColumns());
  for (const cal::ParameterEstimate& p : fit.parameters) {
    double used = std::nan("");
    if (usable && p.name == "neighbour_risk") used = fitted.neighbour_risk;
    for (std::size_t b = 0; usable && b < s.bands.size(); ++b) {
      if (p.name == "height_prior[" + std::to_string(b) + "]") {
        used = fitted.height_prior.At(s.bands[b]);
      }
      if (p.name == "prior_scale[" + std::to_string(b) + "]") {
        used = p.status == cal::ParameterStatus::kNotIdentifiable ? 1.0 : p.estimate;
      }
    }
    AddRunRow(
        table, run,
        {std::string(EnumToString(s.model)), p.name,
         Table::Cell(std::string(EnumToString(p.status))), Table::Cell(p.estimate),
         Table::Cell(p.standard_error), Table::Cell(p.lower_95), Table::Cell(p.upper_95),
         Table::Cell(p.interval_method), Table::Cell(used),
         Table::Cell(usable ? p.note : std::string(EnumToString(fit.status)) + ": " + error)});
  }
  if (!usable) return std::nullopt;
  return fitted;
}

void RunCalibration(ExperimentContext& ctx) {
  const Setup s = ReadSetup(ctx);
  std::optional<RiskModelOptions> fitted;
  if (s.phase == "evaluate") {
    const std::string path = ctx.String("fitted-params");
    if (path.empty()) {
      throw ExperimentError("--phase evaluate needs --fitted-params FILE (a fitted YAML)");
    }
    RiskModelOptions loaded = s.defaults;
    std::string error;
    if (!cal::LoadRiskParams(path, &loaded, &error)) {
      throw ExperimentError("--fitted-params: " + error);
    }
    fitted = loaded;
  }
  bool fitted_yet = s.phase != "all";
  for (int run : ctx.MyRuns()) {
    const bool train = s.phase == "train" || (s.phase == "all" && run < s.train_missions);
    if (train) {
      FlyAndRecord(ctx, s, run, MissionSeed(ctx, run, true), "train", "default", nullptr);
      ctx.UnitDone();
      continue;
    }
    if (!fitted_yet) {
      fitted = FitTraining(ctx, s, run);
      fitted_yet = true;
    }
    const std::uint64_t seed =
        MissionSeed(ctx, s.phase == "all" ? run - s.train_missions : run, false);
    FlyAndRecord(ctx, s, run, seed, "evaluate", "default", nullptr);
    // Without a usable fit (e.g. no crash in training) only the defaults fly; the summary says so.
    if (fitted) FlyAndRecord(ctx, s, run, seed, "evaluate", "fitted", &*fitted);
    ctx.UnitDone();
  }
}

}  // namespace

Experiment MakeCalibrationExperiment() {
  Experiment e;
  e.name = "calibration";
  e.description =
      "closing the loop: train missions with default risk parameters, fit p_n and the "
      "height prior, fly held-out missions with defaults and fitted (paired); --phase "
      "all|train|evaluate for sharding";
  e.default_runs = 130;  // 30 training missions, 100 held-out pairs
  e.quick_runs = 4;      // 3 training missions, 1 held-out pair, 1 goal each
  using T = ParameterSpec::Type;
  e.parameters = {
      {"phase", T::kString, "all",
       "all (train, fit, evaluate in one process), train or evaluate (shardable)"},
      {"train-missions", T::kInt, "30",
       "phase all: runs below this are training missions (--quick: 3 unless given)"},
      {"fitted-params", T::kString, "", "phase evaluate: the fitted YAML (e.g. train's)"},
      {"use", T::kString, "estimate",
       "fitted values the planner gets: estimate (MLE) or upper-limit (95% upper limits)"},
      {"world", T::kString, "default", "built-in world or world YAML"},
      {"strategy", T::kString, "prior", "risk, prior or smooth (the strategies with a risk model)"},
      {"goals", T::kInt, "3", "random goals per mission (--quick: 1 unless given)"},
      {"cruise-speed", T::kDouble, "6", "path-following speed, m/s (the sim default is 3)"},
      {"gusts", T::kDouble, "3", "gust standard deviation per axis, m/s"},
      {"goal-timeout", T::kDouble, "120", "seconds before a goal is given up"},
      {"bands", T::kString, "0,3,6", "lower edges of the fitted height-prior bands, metres"},
      {"model", T::kString, "planner",
       "fit whose p_n and prior the planner gets: planner (the strategy's risk preset's own "
       "form), default or scaled (its occupancy factor s is dropped: the planner has none)"},
      {"prior-log-sd", T::kDouble, "1",
       "model planner: sd (log units) of the log-normal prior around the hand-set values; 0: "
       "maximum likelihood"},
  };
  e.run = RunCalibration;
  e.summarise = SummariseCalibration;
  return e;
}

}  // namespace riskplan::experiments
