// `riskplan experiment calibration`: closing the loop of the risk-model
// calibration in rounds (calibration_rounds.h). Round k flies --train-missions training missions
// around its parameters (from --start: the strategy's hand-set values or mis-set ones), each
// explored within the stated ranges (a log-uniform factor per parameter, one band flown blind in
// B of every B + 1 missions); all training traversals so far are fitted (calibration/risk_fit.h,
// model planner by default); the round is accepted only if that fit predicts the crashes of the
// round's own missions (exact Poisson-binomial 95 % interval), and an accepted round moves the
// parameters toward the fit by at most --max-step times their hand-set values. Held-out missions
// (other seeds) then fly with the hand-set defaults, with the calibrated parameters and, from a
// mis-set start, with the mis-set ones: a paired comparison (same goals, gusts, camera noise).
//
// Runs and shards. Run r is one mission seed (ctx.RunSeed(r)). The fit needs every training
// mission, so the phases are:
//   --phase all       runs 0 .. rounds * train-missions - 1 train (run r in round r /
//   train-missions),
//                     the rest evaluate; the fits happen in the process between the rounds, so it
//                     needs the whole experiment in one shard;
//   --phase train     every run is a training mission of one round around --start (explored);
//                     shardable; the summary fits the merged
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

#include "riskplan/calibration/risk_params_io.h"
#include "riskplan/experiments/calibration_loop.h"
#include "riskplan/experiments/calibration_rounds.h"
#include "riskplan/experiments/experiment_list.h"
#include "riskplan/maps/world_file.h"

namespace riskplan::experiments {
namespace {

namespace cal = riskplan::calibration;

const std::vector<Column>& MissionColumns() {
  static const std::vector<Column> c{{"phase"},
                                     {"params"},
                                     {"round"},
                                     {"blind_band"},
                                     {"mission_seed"},
                                     {"strategy"},
                                     {"goals"},
                                     {"goals_attempted"},
                                     {"goals_reached"},
                                     {"goals_timed_out"},
                                     {"crashed"},
                                     {"crash_cause"},
                                     {"crash_attribution"},
                                     {"crash_nearest"},
                                     {"crash_altitude_m"},
                                     {"crash_cross_track_m"},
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
                                     {"risk_scale"},
                                     {"lambda"},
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

const std::vector<Column>& RoundColumns() {
  static const std::vector<Column> c{{"round"},
                                     {"missions"},
                                     {"crashed_missions"},
                                     {"traversals"},
                                     {"flown_parameters"},
                                     {"flown_predicted_crashes"},
                                     {"flown_low_95"},
                                     {"flown_high_95"},
                                     {"fit_traversals"},
                                     {"fit_status"},
                                     {"fitted_parameters"},
                                     {"predicted_crashes"},
                                     {"predicted_sd"},
                                     {"low_95"},
                                     {"high_95"},
                                     {"observed_crashes"},
                                     {"interval_method"},
                                     {"accepted"},
                                     {"reason"},
                                     {"next_parameters"}};
  return c;
}

const std::vector<Column>& FitColumns() {
  static const std::vector<Column> c{{"round"},    {"model"},          {"parameter"}, {"status"},
                                     {"estimate"}, {"standard_error"}, {"lower_95"},  {"upper_95"},
                                     {"method"},   {"used_value"},     {"note"}};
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
  // The rounds (phase all; train flies one round around `start`).
  int rounds = 1;
  bool mis_set_start = false;
  double max_step = 0.5;
  ExplorationOptions exploration;
  LoopParameters hand_set, start;
  cal::FitOptions fit_options;  // bands, model, planner form, prior, min crashes
  int TrainingRuns() const { return phase == "all" ? rounds * train_missions : 0; }
};

Setup ReadSetup(ExperimentContext& ctx) {
  Setup s;
  s.phase = ctx.String("phase");
  if (s.phase != "all" && s.phase != "train" && s.phase != "evaluate") {
    throw ExperimentError("--phase: '" + s.phase + "' is not one of all, train, evaluate");
  }
  s.train_missions = static_cast<int>(ctx.Int("train-missions"));
  if (ctx.quick() && ctx.options().parameters.count("train-missions") == 0) s.train_missions = 3;
  s.rounds = static_cast<int>(ctx.Int("rounds"));
  if (ctx.quick() && ctx.options().parameters.count("rounds") == 0) s.rounds = 1;
  if (s.rounds < 1) throw ExperimentError("--rounds must be >= 1");
  if (s.phase == "all") {
    if (s.train_missions < 1 ||
        static_cast<std::int64_t>(s.train_missions) * s.rounds >= ctx.runs()) {
      throw ExperimentError("--train-missions: " + std::to_string(s.train_missions) + " x " +
                            std::to_string(s.rounds) + " rounds must be in [1, runs - 1] (runs " +
                            std::to_string(ctx.runs()) +
                            "): phase all flies rounds x train-missions training runs, the rest "
                            "held out");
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
  s.settings.crash_cost = ctx.Double("crash-cost");
  s.settings.obstacle_clearance = ctx.Bool("clearance");
  if (!(s.settings.crash_cost > 0.0 && std::isfinite(s.settings.crash_cost))) {
    throw ExperimentError("--crash-cost must be finite and > 0 (metres of flight per crash)");
  }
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
  const std::string start = ctx.String("start");
  if (start != "defaults" && start != "mis-set") {
    throw ExperimentError("--start: '" + start + "' is not one of defaults, mis-set");
  }
  s.mis_set_start = start == "mis-set";
  s.max_step = ctx.Double("max-step");
  if (!(s.max_step > 0.0 && s.max_step <= 100.0)) {
    throw ExperimentError("--max-step must be in (0, 100] (a fraction of the hand-set values)");
  }
  s.exploration.factor = ctx.Double("explore-factor");
  s.exploration.blind_legs = ctx.Bool("blind-legs");
  std::string why;
  if (!s.exploration.IsValid(&why)) throw ExperimentError("--explore-factor: " + why);
  if (s.rounds > 1 && s.model != cal::RiskFitModel::kPlanner) {
    throw ExperimentError("--rounds " + std::to_string(s.rounds) +
                          " needs --model planner (the rounds step in the planner's parameters)");
  }
  const int bands = static_cast<int>(s.bands.size());
  s.hand_set = HandSetParameters(s.defaults, bands);
  s.start = s.mis_set_start ? MisSetParameters(bands) : s.hand_set;
  s.fit_options.band_min_altitude_in_meters = s.bands;
  s.fit_options.model = s.model;
  s.fit_options.planner_form = s.defaults;
  s.fit_options.prior_log_sd = s.prior_log_sd;
  s.fit_options.min_crashes = static_cast<int>(ctx.Int("min-crashes"));
  const std::string scale = ctx.String("risk-scale");
  if (scale != "fit" && scale != "fixed") {
    throw ExperimentError("--risk-scale: '" + scale + "' is not one of fit, fixed");
  }
  s.fit_options.fit_risk_scale = scale == "fit" && s.model == cal::RiskFitModel::kPlanner;
  if (s.fit_options.min_crashes < 1) throw ExperimentError("--min-crashes must be >= 1");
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

// Flies one mission and adds its rows; returns its traversal records.
std::vector<cal::TraversalRecord> FlyAndRecord(ExperimentContext& ctx, const Setup& s, int run,
                                               std::uint64_t seed, const std::string& phase,
                                               const std::string& params,
                                               const RiskModelOptions* risk, int round = -1,
                                               int blind_band = -1) {
  const auto start = std::chrono::steady_clock::now();
  const sim::MissionOptions options = LoopMissionOptions(s.settings, seed, risk);
  const LoopMission m = FlyLoopMission(s.world, options, run);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string seed_cell = std::to_string(seed);
  std::int64_t unknown = 0;
  for (const cal::TraversalRecord& r : m.records) unknown += r.unknown ? 1 : 0;
  const bool crashed = m.summary.crashes > 0;
  const sim::StrategyParameters& sp = options.strategy_parameters;
  AddRunRow(
      ctx.table("missions", MissionColumns()), run,
      {phase, params, round < 0 ? std::string("-") : Table::Cell(round),
       // Empty for none: a numeric column in every shard, whichever runs it holds.
       blind_band < 0 ? std::string() : Table::Cell(blind_band), seed_cell, ctx.String("strategy"),
       Table::Cell(s.settings.goals), Table::Cell(m.goals_attempted),
       Table::Cell(m.summary.goals_reached), Table::Cell(m.summary.goals_timed_out),
       Table::Cell(crashed ? 1 : 0),
       Table::Cell(m.summary.crash_cause.empty() ? "none" : m.summary.crash_cause),
       // Why (sim/crash_attribution.h), into what, how low and how far off the plan; empty
       // numbers without a crash, so that the columns stay numeric in every shard.
       Table::Cell(m.summary.crash_attribution), Table::Cell(crashed ? m.crash_nearest : "none"),
       crashed ? Table::Cell(m.crash_altitude_in_meters) : std::string(),
       crashed ? Table::Cell(m.crash_cross_track_in_meters) : std::string(),
       Table::Cell(m.summary.simulated_time_in_seconds), Table::Cell(m.summary.energy_in_joules),
       Table::Cell(m.summary.distance_flown_in_meters), Table::Cell(m.reached_time_in_seconds),
       Table::Cell(m.reached_energy_in_joules), Table::Cell(m.reached_distance_in_meters),
       Table::Cell(static_cast<std::int64_t>(m.records.size())), Table::Cell(unknown),
       Table::Cell(sp.neighbour_risk),
       Table::Cell(s.settings.strategy == sim::Strategy::kRisk ? std::string("none (strategy risk)")
                                                               : DescribePrior(sp.height_prior)),
       Table::Cell(sp.risk_scale), Table::Cell(sp.risk_weight * sp.risk_scale), Table::Cell(wall)});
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
  return m.records;
}

// Every training record flown so far, from the traversals table.
std::vector<cal::TraversalRecord> TrainingRecords(ExperimentContext& ctx) {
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
  return records;
}

// Fits `records`; the estimates go to the `fit` table (tagged with the round), and `flown` gets
// the planner's options of the fit (p_n and prior; nullopt without a usable estimate).
cal::FitSummary FitAndRecord(ExperimentContext& ctx, const Setup& s, int run, int round,
                             const std::vector<cal::TraversalRecord>& records,
                             std::optional<RiskModelOptions>* flown) {
  const cal::FitSummary fit = cal::FitRiskModel(records, s.fit_options);
  RiskModelOptions fitted;
  std::vector<std::string> notes;
  std::string error;
  const bool usable = FittedRiskOptions(fit, s.defaults, s.upper_limits, &fitted, &notes, &error);
  Table& table = ctx.table("fit", FitColumns());
  for (const cal::ParameterEstimate& p : fit.parameters) {
    double used = std::nan("");
    if (usable && p.name == "neighbour_risk") used = fitted.neighbour_risk;
    if (usable && p.name == "risk_scale") used = fitted.risk_scale;
    for (std::size_t b = 0; usable && b < s.bands.size(); ++b) {
      if (p.name == "height_prior[" + std::to_string(b) + "]") {
        used = fitted.height_prior.At(s.bands[b]);
      }
      if (p.name == "prior_scale[" + std::to_string(b) + "]") {
        // With the risk scale the fit's term is s * m_b; the planner flies m_b.
        used = p.status == cal::ParameterStatus::kNotIdentifiable
                   ? 1.0
                   : p.estimate / (usable ? fitted.risk_scale : 1.0);
      }
    }
    AddRunRow(
        table, run,
        {Table::Cell(round), std::string(EnumToString(s.model)), p.name,
         Table::Cell(std::string(EnumToString(p.status))), Table::Cell(p.estimate),
         Table::Cell(p.standard_error), Table::Cell(p.lower_95), Table::Cell(p.upper_95),
         Table::Cell(p.interval_method), Table::Cell(used),
         Table::Cell(usable ? p.note : std::string(EnumToString(fit.status)) + ": " + error)});
  }
  if (usable) *flown = fitted;
  return fit;
}

// The loop's state between rounds (phase all).
struct LoopState {
  LoopParameters current;  // what the round flies (before exploration)
  bool any_accepted = false;
  // The round's missions: flown parameters and records.
  std::vector<LoopParameters> flown;
  std::vector<std::vector<cal::TraversalRecord>> records;
  int crashed_missions = 0;
  std::optional<RiskModelOptions> non_planner_fit;  // models default / scaled (one round)
};

std::string Cell(const cal::FitSummary& fit, const LoopParameters& p) {
  return fit.HasEstimate() ? p.Describe() : std::string("-");
}

// Ends round `round`: fits every training record so far, checks the fit (and the parameters the
// round flew) against the round's own missions, accepts or rejects the round and sets the next
// round's parameters; one row of the `rounds` table.
void CloseRound(ExperimentContext& ctx, const Setup& s, int run, int round, LoopState* state) {
  const LoopParameters round_base = state->current;
  const std::vector<cal::TraversalRecord> all = TrainingRecords(ctx);
  std::optional<RiskModelOptions> fitted_options;
  const cal::FitSummary fit = FitAndRecord(ctx, s, run, round, all, &fitted_options);
  std::vector<cal::TraversalRecord> own;
  std::vector<PredictedGroup> flown_groups;
  std::int64_t flown_observed = 0;
  std::string error;
  for (std::size_t m = 0; m < state->records.size(); ++m) {
    own.insert(own.end(), state->records[m].begin(), state->records[m].end());
    AppendPredictedGroups(ParametersAsModel(state->flown[m], s.fit_options), state->records[m],
                          &flown_groups, &flown_observed, &error);
  }
  const CrashPrediction flown = PredictCrashes(flown_groups, flown_observed);
  CrashPrediction predicted;
  predicted.observed = flown_observed;
  if (fit.HasEstimate()) PredictRecordCrashes(fit, own, &predicted, &error);
  const RoundDecision decision = JudgeRound(fit, predicted);
  LoopParameters fitted = state->current;
  if (fit.HasEstimate() && s.model == cal::RiskFitModel::kPlanner) {
    cal::FitSummary used = fit;
    for (cal::ParameterEstimate& p : used.parameters) {
      if (s.upper_limits && p.status != cal::ParameterStatus::kNotIdentifiable &&
          std::isfinite(p.upper_95)) {
        p.estimate = p.upper_95;
      }
    }
    ParametersFromFit(used, s.hand_set, &fitted);
  }
  if (decision.accepted) {
    state->any_accepted = true;
    if (s.model == cal::RiskFitModel::kPlanner) {
      state->current = LimitStep(state->current, fitted, s.hand_set, s.max_step);
    } else {
      state->non_planner_fit = fitted_options;
    }
  }
  std::int64_t crashes = 0;
  for (const cal::TraversalRecord& r : own) crashes += r.crashed ? 1 : 0;
  const LoopParameters& base = state->current;
  AddRunRow(ctx.table("rounds", RoundColumns()), run,
            {Table::Cell(round),
             Table::Cell(static_cast<std::int64_t>(state->records.size())),
             Table::Cell(state->crashed_missions),
             Table::Cell(static_cast<std::int64_t>(own.size())),
             round_base.Describe(),
             Table::Cell(flown.expected),
             Table::Cell(flown.low_95),
             Table::Cell(flown.high_95),
             Table::Cell(static_cast<std::int64_t>(all.size())),
             std::string(EnumToString(fit.status)),
             Cell(fit, fitted),
             fit.HasEstimate() ? Table::Cell(predicted.expected) : std::string("-"),
             fit.HasEstimate() ? Table::Cell(predicted.sd) : std::string("-"),
             fit.HasEstimate() ? Table::Cell(predicted.low_95) : std::string("-"),
             fit.HasEstimate() ? Table::Cell(predicted.high_95) : std::string("-"),
             Table::Cell(crashes),
             predicted.method,
             decision.accepted ? "yes" : "no",
             decision.reason,
             base.Describe()});
  state->flown.clear();
  state->records.clear();
  state->crashed_missions = 0;
}

// Salted mission seed for the exploration stream (so the factors are not the mission's streams).
std::uint64_t ExplorationSeed(std::uint64_t mission_seed) {
  std::uint64_t z = mission_seed ^ 0x6578706c6f726521ULL;  // "explore!"
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

RiskModelOptions RiskOf(const Setup& s, const LoopParameters& p) {
  RiskModelOptions out;
  std::string error;
  if (!ParametersToRiskOptions(p, s.fit_options, s.defaults, &out, &error)) {
    throw ExperimentError("parameters " + p.Describe() + ": " + error);
  }
  return out;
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
  const RiskModelOptions mis_set = RiskOf(s, MisSetParameters(static_cast<int>(s.bands.size())));
  LoopState state;
  state.current = s.start;
  bool fitted_yet = s.phase != "all";
  for (int run : ctx.MyRuns()) {
    const bool train = s.phase == "train" || (s.phase == "all" && run < s.TrainingRuns());
    if (train) {
      const int round = s.phase == "all" ? run / s.train_missions : 0;
      if (s.phase == "all" && round > 0 && run % s.train_missions == 0) {
        CloseRound(ctx, s, run, round - 1, &state);
      }
      const std::uint64_t seed = MissionSeed(ctx, run, true);
      const ExploredMission explored =
          ExploreParameters(state.current, s.exploration, ExplorationSeed(seed), run);
      const RiskModelOptions risk = RiskOf(s, explored.parameters);
      const std::vector<cal::TraversalRecord> records =
          FlyAndRecord(ctx, s, run, seed, "train", "explore", &risk, round, explored.blind_band);
      state.flown.push_back(explored.parameters);
      state.records.push_back(records);
      for (const cal::TraversalRecord& r : records) state.crashed_missions += r.crashed ? 1 : 0;
      ctx.UnitDone();
      continue;
    }
    if (!fitted_yet) {
      CloseRound(ctx, s, run, s.rounds - 1, &state);
      if (state.any_accepted) {
        fitted = s.model == cal::RiskFitModel::kPlanner ? RiskOf(s, state.current)
                                                        : state.non_planner_fit;
      }
      fitted_yet = true;
    }
    const std::uint64_t seed =
        MissionSeed(ctx, s.phase == "all" ? run - s.TrainingRuns() : run, false);
    FlyAndRecord(ctx, s, run, seed, "evaluate", "default", nullptr);
    if (s.mis_set_start) FlyAndRecord(ctx, s, run, seed, "evaluate", "mis-set", &mis_set);
    // Without an accepted round (e.g. no crash in training) the calibrated side is not flown; the
    // summary says so.
    if (fitted) FlyAndRecord(ctx, s, run, seed, "evaluate", "fitted", &*fitted);
    ctx.UnitDone();
  }
}

}  // namespace

Experiment MakeCalibrationExperiment() {
  Experiment e;
  e.name = "calibration";
  e.description =
      "closing the loop in rounds: explored training missions, fit p_n, the height prior and the "
      "risk scale (lambda = crash cost x scale), "
      "accept a round only if its fit predicts its missions' crashes, step toward it; fly "
      "held-out missions with defaults, calibrated (and mis-set) parameters (paired); --phase "
      "all|train|evaluate for sharding";
  e.default_runs = 130;  // 3 rounds of 10 training missions, 100 held-out pairs
  e.quick_runs = 4;      // 1 round of 3 training missions, 1 held-out pair, 1 goal each
  using T = ParameterSpec::Type;
  e.parameters = {
      {"phase", T::kString, "all",
       "all (train, fit, evaluate in one process), train or evaluate (shardable)"},
      {"train-missions", T::kInt, "10",
       "phase all: training missions per round (--quick: 3 unless given)"},
      {"rounds", T::kInt, "3",
       "phase all: train-fit-fly rounds; runs below rounds x train-missions train (--quick: 1)"},
      {"start", T::kString, "defaults",
       "parameters the first round flies: defaults (the strategy's hand-set p_n and prior) or "
       "mis-set (p_n 0 and a zero prior)"},
      {"max-step", T::kDouble, "0.5",
       "an accepted round moves each parameter toward its fit by at most this times its "
       "hand-set value"},
      {"explore-factor", T::kDouble, "2",
       "training missions fly each parameter times a log-uniform factor in [1/F, F] (1: none)"},
      {"blind-legs", T::kBool, "true",
       "training mission k flies band k mod (bands + 1) blind (its prior factor 0; the last "
       "slot: none)"},
      {"fitted-params", T::kString, "", "phase evaluate: the fitted YAML (e.g. train's)"},
      {"use", T::kString, "estimate",
       "fitted values the planner gets: estimate (MLE) or upper-limit (95% upper limits)"},
      {"world", T::kString, "default", "built-in world or world YAML"},
      {"strategy", T::kString, "prior", "risk, prior or smooth (the strategies with a risk model)"},
      {"goals", T::kInt, "3", "random goals per mission (--quick: 1 unless given)"},
      {"cruise-speed", T::kDouble, "6", "path-following speed, m/s (the sim default is 3)"},
      {"gusts", T::kDouble, "6",
       "gust standard deviation per axis, m/s (at 3 no mission crashed: 0 crashes in 4713 "
       "training traversals, nothing to fit; at 6 about 15-25 % of 3-goal missions crash)"},
      {"goal-timeout", T::kDouble, "120", "seconds before a goal is given up"},
      {"bands", T::kString, "0,3,6", "lower edges of the fitted height-prior bands, metres"},
      {"model", T::kString, "planner",
       "fit whose p_n and prior the planner gets: planner (the strategy's risk preset's own "
       "form), default or scaled (its occupancy factor s is dropped: the planner has none)"},
      {"min-crashes", T::kInt, "5",
       "fewer crashes in the training traversals than this: no estimate (the round is rejected)"},
      {"risk-scale", T::kString, "fit",
       "model planner: fit (a risk scale s: crash hazard = s x the planner's risk, flown as "
       "lambda = crash-cost x s) or fixed (s = 1: the risk read as the hazard)"},
      {"crash-cost", T::kDouble, "500",
       "the stated cost of one crash in metres of flight; the planner flies lambda = crash-cost x "
       "risk scale"},
      {"clearance", T::kBool, "true",
       "every mission (training, defaults, calibrated, mis-set) flies the clearance: every "
       "neighbour of an observed obstacle is illegal whatever p_n, a hard rule the fit never "
       "changes (false: the preset's rule alone)"},
      {"prior-log-sd", T::kDouble, "1",
       "model planner: sd (log units) of the log-normal prior around the hand-set values; 0: "
       "maximum likelihood"},
  };
  e.run = RunCalibration;
  e.summarise = SummariseCalibration;
  return e;
}

}  // namespace riskplan::experiments
