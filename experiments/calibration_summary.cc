// The summary of `riskplan experiment calibration` (calibration_experiment.cc): from the CSV
// tables only. It refits the training traversals (the same records as the run's fit, so the same
// estimates), compares the models, writes fitted.yaml (phases train and all), the before / after
// table of the held-out missions with intervals, the paired comparison, the held-out check of the
// fitted crash probabilities, the reliability plot, and the claims.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "riskplan/calibration/risk_fit.h"
#include "riskplan/calibration/risk_params_io.h"
#include "riskplan/core/io/atomic_file.h"
#include "riskplan/experiments/calibration_loop.h"
#include "riskplan/experiments/calibration_rounds.h"
#include "riskplan/framework/claim_statistics.h"
#include "riskplan/framework/run_info.h"
#include "riskplan/framework/verdict.h"

namespace riskplan::experiments {
namespace {

namespace cal = riskplan::calibration;

std::string Param(const SummaryInput& in, const std::string& name) {
  const auto it = in.parameters.find(name);
  return it == in.parameters.end() ? std::string() : it->second;
}

// Records of one phase/params (empty: any params) from the traversals table.
std::vector<cal::TraversalRecord> Records(const CsvTable& t, const std::string& phase,
                                          const std::string& params) {
  const std::vector<std::string> ph = t.Strings("phase"), pa = t.Strings("params"),
                                 seed = t.Strings("mission_seed");
  const std::vector<double> run = t.Numbers("run"), occ = t.Numbers("occupancy"),
                            nb = t.Numbers("neighbourhood"), unknown = t.Numbers("unknown"),
                            alt = t.Numbers("altitude_m"), crashed = t.Numbers("crashed");
  std::vector<cal::TraversalRecord> out;
  for (std::size_t i = 0; i < ph.size(); ++i) {
    if (ph[i] != phase || (!params.empty() && pa[i] != params)) continue;
    cal::TraversalRecord r;
    r.flight = static_cast<std::int64_t>(run[i]);
    r.occupancy = occ[i];
    r.neighbourhood = nb[i];
    r.unknown = unknown[i] != 0.0;
    r.altitude_in_meters = alt[i];
    r.crashed = crashed[i] != 0.0;
    out.push_back(r);
  }
  return out;
}

struct Side {
  std::int64_t missions = 0, crashed = 0, attempted = 0, reached = 0, timed_out = 0;
  std::vector<double> time, energy, distance;  // per reached goal
};

std::string Rate(std::int64_t y, std::int64_t n) {
  if (n == 0) return "-";
  return std::to_string(y) + "/" + std::to_string(n) + " = " +
         FormatInterval(ProportionInterval(y, n), 3);
}

std::string ReliabilityCsv(const cal::FitSummary& fit, const cal::CalibrationTable& table,
                           const std::string& what) {
  std::ostringstream out;
  out << "# " << what << "\n# " << fit.BriefReport() << "\n";
  out << "kind,label,traversals,observed_crashes,predicted_crashes,observed_rate,predicted_rate,"
         "observed_low_95,observed_high_95\n";
  auto rows = [&](const char* kind, const std::vector<cal::CalibrationBin>& bins) {
    for (const cal::CalibrationBin& b : bins) {
      const Interval w = ProportionInterval(b.observed_crashes, b.traversals);
      out << kind << ",\"" << b.label << "\"," << b.traversals << "," << b.observed_crashes << ","
          << Table::Cell(b.predicted_crashes) << "," << Table::Cell(b.observed_rate()) << ","
          << Table::Cell(b.mean_predicted_probability()) << "," << Table::Cell(w.low) << ","
          << Table::Cell(w.high) << "\n";
    }
  };
  rows("decile", table.by_decile);
  rows("band", table.by_band);
  return out.str();
}

// "0:0.2 3:0.1" (DescribePrior) -> the prior; false when not of that form.
bool ParsePrior(const std::string& text, HeightPrior* out) {
  HeightPrior p;  // starts as the zero prior's one band: cleared, or its 0 m edge would repeat
  p.min_altitude_in_meters.clear();
  p.probability.clear();
  std::istringstream in(text);
  std::string item;
  while (in >> item) {
    const std::size_t colon = item.find(':');
    if (colon == std::string::npos) return false;
    try {
      p.min_altitude_in_meters.push_back(std::stod(item.substr(0, colon)));
      p.probability.push_back(std::stod(item.substr(colon + 1)));
    } catch (const std::exception&) {
      return false;
    }
  }
  if (p.probability.empty()) return false;
  *out = p;
  return true;
}

bool WriteText(const std::string& path, const std::string& text) {
  std::string error;
  return WriteFileAtomically(path, text, &error);
}

}  // namespace

SummaryOutput SummariseCalibration(const SummaryInput& in) {
  SummaryOutput out;
  std::ostringstream md;
  const CsvTable& missions = in.tables.at("missions");
  const std::string phase = Param(in, "phase");
  md << "Phase `" << phase << "`; strategy `" << Param(in, "strategy") << "`, world `"
     << Param(in, "world") << "`, "
     << (missions.rows.empty() ? std::string("?") : missions.Strings("goals").front())
     << " goals per mission, cruise " << Param(in, "cruise-speed") << " m/s, gusts "
     << Param(in, "gusts") << " m/s per axis, fitted bands from " << Param(in, "bands")
     << " m, planner gets the " << Param(in, "use") << ". The loop starts from the "
     << (Param(in, "start") == "mis-set" ? "mis-set parameters (p_n 0, zero prior)"
                                         : "strategy's hand-set p_n and prior")
     << (phase == "all" ? " and runs " + Param(in, "rounds") + " round(s) of " +
                              Param(in, "train-missions") + " training missions"
                        : std::string(" (phase ") + phase +
                              ": every run is a training mission of one round, or a held-out "
                              "mission)")
     << "; each training mission flies every parameter times a log-uniform "
     << "factor in [1/" << Param(in, "explore-factor") << ", " << Param(in, "explore-factor") << "]"
     << (Param(in, "blind-legs") == "false" ? "" : " and one band in B of every B + 1 blind")
     << "; after a round, all training traversals so far are fitted, and the round is accepted "
     << "only if the fit's exact Poisson-binomial 95 % interval holds the crashes of the round's "
     << "own missions; an accepted round moves each parameter toward its fit by at most "
     << Param(in, "max-step") << " times its hand-set value. Each held-out mission (other seeds) "
     << "flies with the hand-set defaults, the calibrated parameters and, from a mis-set start, "
     << "the mis-set ones (same goals, gusts and camera noise: a paired comparison)."
     << (Param(in, "clearance") == "true"
             ? " Every mission flies the clearance: every neighbour of an observed obstacle is "
               "illegal whatever p_n (docs/risk_model.md)."
             : "")
     << "\n\n";

  // Missions by side.
  std::map<std::string, Side> sides;  // "train/default", "evaluate/default", "evaluate/fitted"
  {
    const auto ph = missions.Strings("phase"), pa = missions.Strings("params");
    const auto crashed = missions.Numbers("crashed"),
               attempted = missions.Numbers("goals_attempted"),
               reached = missions.Numbers("goals_reached"),
               timed_out = missions.Numbers("goals_timed_out");
    for (std::size_t i = 0; i < ph.size(); ++i) {
      Side& s = sides[ph[i] + "/" + pa[i]];
      ++s.missions;
      s.crashed += crashed[i] != 0.0;
      s.attempted += static_cast<std::int64_t>(attempted[i]);
      s.reached += static_cast<std::int64_t>(reached[i]);
      s.timed_out += static_cast<std::int64_t>(timed_out[i]);
    }
  }
  // Paired goals: (mission seed, goal) reached on both sides of a held-out mission.
  std::map<std::pair<std::string, std::string>, std::map<std::string, double>> goal_time;
  if (in.tables.count("goals")) {
    const CsvTable& g = in.tables.at("goals");
    const auto ph = g.Strings("phase"), pa = g.Strings("params"), seed = g.Strings("mission_seed"),
               index = g.Strings("goal"), outcome = g.Strings("outcome");
    const auto time = g.Numbers("time_s"), energy = g.Numbers("energy_j"),
               distance = g.Numbers("distance_m");
    for (std::size_t i = 0; i < ph.size(); ++i) {
      if (outcome[i] != "reached") continue;
      Side& s = sides[ph[i] + "/" + pa[i]];
      s.time.push_back(time[i]);
      s.energy.push_back(energy[i] / 1000.0);
      s.distance.push_back(distance[i]);
      if (ph[i] == "evaluate") goal_time[{seed[i], index[i]}][pa[i]] = time[i];
    }
  }
  std::vector<std::vector<std::string>> rows;
  for (const char* key :
       {"train/explore", "evaluate/default", "evaluate/mis-set", "evaluate/fitted"}) {
    if (!sides.count(key)) continue;
    const Side& s = sides[key];
    rows.push_back({key, std::to_string(s.missions), Rate(s.crashed, s.missions),
                    Rate(s.crashed, s.attempted), Rate(s.reached, s.attempted),
                    s.time.empty() ? "-" : FormatInterval(MeanInterval(s.time), 1),
                    s.energy.empty() ? "-" : FormatInterval(MeanInterval(s.energy), 2),
                    s.distance.empty() ? "-" : FormatInterval(MeanInterval(s.distance), 1)});
  }
  md << "## Missions\n\n"
     << MarkdownTable({"phase/params", "missions", "crashed missions", "crashes per attempted goal",
                       "goals reached", "time per reached goal (s)", "energy per reached goal (kJ)",
                       "distance per reached goal (m)"},
                      rows)
     << "\nIntervals: Wilson 95% for rates, normal 95% for means.\n\n";
  if (missions.ColumnIndex("crash_attribution") >= 0 &&
      missions.ColumnIndex("crash_nearest") >= 0) {
    // Crashes by the simulator's class (sim/crash_attribution.h), the follower's split by what
    // was hit: only unobserved and accepted-risk crashes are about the risk model's prices.
    const std::vector<std::string> classes{"unobserved", "accepted-risk", "follower, ground",
                                           "follower, solid", "planner"};
    const auto ph = missions.Strings("phase"), pa = missions.Strings("params"),
               attribution = missions.Strings("crash_attribution"),
               nearest = missions.Strings("crash_nearest");
    std::map<std::string, std::map<std::string, int>> counts;
    for (std::size_t i = 0; i < ph.size(); ++i) {
      if (attribution[i] == "none" || attribution[i].empty()) continue;
      const std::string cls =
          attribution[i] == "follower"
              ? std::string(nearest[i] == "ground" ? "follower, ground" : "follower, solid")
              : attribution[i];
      ++counts[ph[i] + "/" + pa[i]][cls];
    }
    std::vector<std::vector<std::string>> cause_rows;
    for (const char* key :
         {"train/explore", "evaluate/default", "evaluate/mis-set", "evaluate/fitted"}) {
      if (!sides.count(key)) continue;
      std::vector<std::string> row{key};
      int other = 0, all = 0;
      for (const auto& [cls, n] : counts[key]) {
        all += n;
        if (std::find(classes.begin(), classes.end(), cls) == classes.end()) other += n;
      }
      for (const std::string& cls : classes) row.push_back(std::to_string(counts[key][cls]));
      row.push_back(std::to_string(other));
      row.push_back(std::to_string(all));
      cause_rows.push_back(row);
    }
    md << "## Crashes by cause\n\n"
       << MarkdownTable({"phase/params", "unobserved", "accepted-risk", "follower, ground",
                         "follower, solid", "planner", "other", "all"},
                        cause_rows)
       << "\nThe simulator's class of each crash (sim/crash_attribution.h): unobserved, no cell "
          "of the solid was an obstacle in the map; accepted-risk, observed and the path legal; "
          "follower, farther than the corridor tolerance from the planned path (gusts), into "
          "the ground or a solid; planner, the path was illegal when planned. "
       << (Param(in, "clearance") == "true"
               ? "The fitted parameters price unknown and partly observed cells only: with the "
                 "clearance, the cells beside an observed obstacle are illegal whatever they "
                 "are.\n\n"
               : "Without the clearance the fitted p_n also prices the cells beside an observed "
                 "obstacle: a smaller p_n can bring them under the risk ceiling.\n\n");
  }
  {
    // The parameters each side flew (from the missions table).
    std::map<std::string, std::string> used;
    const auto ph = missions.Strings("phase"), pa = missions.Strings("params"),
               pn = missions.Strings("neighbour_risk"), prior = missions.Strings("height_prior");
    const std::vector<std::string> scale = missions.ColumnIndex("risk_scale") >= 0
                                               ? missions.Strings("risk_scale")
                                               : std::vector<std::string>{};
    for (std::size_t i = 0; i < ph.size(); ++i) {
      used[ph[i] + "/" + pa[i]] =
          pa[i] == "explore"
              ? std::string("explored per mission around the round's parameters (missions.csv)")
              : "p_n " + pn[i] + ", height prior (from m: value) " + prior[i] +
                    (i < scale.size() ? ", risk scale " + scale[i] : std::string());
    }
    std::vector<std::vector<std::string>> u;
    for (const auto& [k, v] : used) u.push_back({k, v});
    md << MarkdownTable({"phase/params", "risk parameters flown"}, u) << "\n";
  }

  // The fit of the training traversals (all models).
  const CsvTable& traversals = in.tables.at("traversals");
  const std::vector<cal::TraversalRecord> train = Records(traversals, "train", "");
  cal::FitOptions fo;
  fo.band_min_altitude_in_meters = ParseBands(Param(in, "bands"), "bands");
  fo.min_crashes = Param(in, "min-crashes").empty() ? 5 : std::stoi(Param(in, "min-crashes"));
  {
    // Model planner's form and hand-set values: the strategy's defaults.
    LoopSettings settings;
    if (EnumFromString(Param(in, "strategy"), &settings.strategy, nullptr) &&
        settings.strategy != sim::Strategy::k2D && settings.strategy != sim::Strategy::k3D) {
      fo.planner_form = StrategyRiskOptions(settings);
    }
    const std::string sd = Param(in, "prior-log-sd");
    fo.prior_log_sd = sd.empty() ? 0.0 : std::stod(sd);
    fo.fit_risk_scale = Param(in, "risk-scale") == "fit";
  }
  std::vector<cal::FitSummary> fits;
  for (const auto& [model, name] : EnumNames<cal::RiskFitModel>::kNames) {
    cal::FitOptions o = fo;
    o.model = model;
    fits.push_back(cal::FitRiskModel(train, o));
  }
  // The fit whose p_n and prior the planner got (--model; default: the planner's own form).
  cal::RiskFitModel chosen = cal::RiskFitModel::kPlanner;
  EnumFromString(Param(in, "model").empty() ? std::string("planner") : Param(in, "model"), &chosen,
                 nullptr);
  const cal::FitSummary* chosen_fit = &fits.front();
  for (const cal::FitSummary& f : fits) {
    if (f.options.model == chosen) chosen_fit = &f;
  }
  const cal::FitSummary& fit = *chosen_fit;
  if (!train.empty()) {
    md << "## Fit of the training traversals\n\nThe planner's form is model `planner` (the "
       << "flown preset's own risk: p_n and a factor on the hand-set prior per band, with a "
       << "log-normal prior of sd " << fo.prior_log_sd << " around the hand-set values; the "
       << "others are fitted for comparison: `default` reads the occupancy as the hazard, "
       << "`scaled` puts a free factor on it, `logistic` is a logistic regression on the same "
       << "features).\n\n```\n";
    for (const cal::FitSummary& f : fits) md << f.FullReport() << "\n";
    md << "model comparison:\n" << cal::ModelComparisonReport(fits) << "```\n\n";
  }
  std::vector<cal::AggregatedRow> train_rows, held_rows;
  std::string error;
  cal::AggregateRecords(train, cal::AggregationEdges(fit.options), &train_rows, &error);
  const std::vector<cal::TraversalRecord> held = Records(traversals, "evaluate", "default");
  cal::AggregateRecords(held, fo.band_min_altitude_in_meters, &held_rows, &error);
  // Where the crashes happened: per side, by altitude band and known / unknown cell.
  {
    std::vector<std::vector<std::string>> crash_rows;
    for (const auto& [phase_name, params] :
         std::vector<std::pair<std::string, std::string>>{{"train", "explore"},
                                                          {"evaluate", "default"},
                                                          {"evaluate", "mis-set"},
                                                          {"evaluate", "fitted"}}) {
      const std::vector<cal::TraversalRecord> side = Records(traversals, phase_name, params);
      if (side.empty()) continue;
      const std::size_t bands = fo.band_min_altitude_in_meters.size();
      std::vector<std::int64_t> crashes(2 * bands, 0), blind(bands, 0);
      for (const cal::TraversalRecord& r : side) {
        const int b = cal::BandOf(fo.band_min_altitude_in_meters, r.altitude_in_meters);
        if (r.unknown) ++blind[b];
        if (r.crashed) ++crashes[2 * b + (r.unknown ? 1 : 0)];
      }
      std::vector<std::string> row{phase_name + "/" + params, std::to_string(side.size())};
      for (std::size_t b = 0; b < bands; ++b) {
        row.push_back(std::to_string(crashes[2 * b]) + " / " + std::to_string(crashes[2 * b + 1]) +
                      " (" + std::to_string(blind[b]) + " blind)");
      }
      crash_rows.push_back(row);
    }
    std::vector<std::string> header{"phase/params", "traversals"};
    for (double edge : fo.band_min_altitude_in_meters) {
      header.push_back("crashes known / unknown from " + FormatFixed(edge, 0) + " m");
    }
    md << "Crash cells by altitude band (and traversals of unknown cells):\n\n"
       << MarkdownTable(header, crash_rows) << "\n";
  }
  if (fit.HasEstimate()) {
    const std::string csv = in.out_dir + "/reliability-plot-data.txt";
    if (WriteText(csv, ReliabilityCsv(fit, cal::ComputeCalibrationTable(fit, train_rows),
                                      "training traversals, model " +
                                          std::string(EnumToString(fit.options.model)))) &&
        RunPlotScript("plot_reliability.py", {csv, in.out_dir + "/reliability.png"})) {
      out.plots.push_back("reliability.png");
    }
    if (phase != "evaluate") {
      // The planner's file, for `riskplan fly --risk-params` and `--phase evaluate`.
      RiskModelOptions fallback;
      sim::Strategy strategy = sim::Strategy::kPrior;
      EnumFromString(Param(in, "strategy"), &strategy, nullptr);
      const sim::MissionOptions defaults = LoopMissionOptions(LoopSettings{strategy}, 1, nullptr);
      fallback.neighbour_risk = defaults.strategy_parameters.neighbour_risk;
      fallback.height_prior = defaults.strategy_parameters.height_prior;
      // The missions flew the clearance (--clearance true; folders made before the option did
      // not); so does the planner's file.
      fallback.obstacle_clearance = Param(in, "clearance") == "true";
      cal::RiskParamsProvenance provenance;
      const std::string folder = in.final_dir.empty() ? in.out_dir : in.final_dir;
      provenance.command_line = "riskplan experiment calibration (summary of " + folder + ")";
      provenance.inputs = {folder + "/traversals.csv"};
      provenance.git_revision = CurrentRunInfo("riskplan experiment").git_revision;
      if (cal::WriteRiskParams(in.out_dir + "/fitted.yaml", fit, fallback, provenance, &error)) {
        md << "Wrote `fitted.yaml` (model " << EnumToString(fit.options.model)
           << "; parameters the data cannot identify keep the "
           << "strategy's values, see its comments).\n\n";
      }
    }
  }

  // The rounds of the loop (phase all).
  if (in.tables.count("rounds") && !in.tables.at("rounds").rows.empty()) {
    const CsvTable& r = in.tables.at("rounds");
    std::vector<std::vector<std::string>> rows_out;
    const auto round = r.Strings("round"), missions_n = r.Strings("missions"),
               crashed = r.Strings("crashed_missions"), flown = r.Strings("flown_parameters"),
               flown_pred = r.Strings("flown_predicted_crashes"),
               flown_lo = r.Strings("flown_low_95"), flown_hi = r.Strings("flown_high_95"),
               status = r.Strings("fit_status"), fitted_p = r.Strings("fitted_parameters"),
               pred = r.Strings("predicted_crashes"), lo = r.Strings("low_95"),
               hi = r.Strings("high_95"), observed = r.Strings("observed_crashes"),
               accepted = r.Strings("accepted"), next = r.Strings("next_parameters");
    for (std::size_t i = 0; i < round.size(); ++i) {
      auto num = [](const std::string& v) {
        try {
          return FormatFixed(std::stod(v), 2);
        } catch (const std::exception&) {
          return v;
        }
      };
      rows_out.push_back({round[i], flown[i], missions_n[i], crashed[i], observed[i],
                          num(flown_pred[i]) + " [" + flown_lo[i] + ", " + flown_hi[i] + "]",
                          status[i], fitted_p[i],
                          pred[i] == "-" ? "-" : num(pred[i]) + " [" + lo[i] + ", " + hi[i] + "]",
                          accepted[i], next[i]});
    }
    md << "## Rounds\n\n"
       << MarkdownTable({"round", "parameters flown (before exploration)", "missions",
                         "crashed missions", "crashes observed",
                         "predicted by the parameters flown [95 %]", "fit", "fitted parameters",
                         "predicted by the fit [95 %]", "accepted", "next round's parameters"},
                        rows_out)
       << "\nParameters: p_n, then the factor m on the hand-set prior per band, then the risk "
       << "scale s (crash hazard = s x the planner's risk; the planner flies lambda = crash cost x "
       << "s, the crash cost "
       << (Param(in, "crash-cost").empty() ? "500" : Param(in, "crash-cost"))
       << " m). Predicted crashes: sum of the per-traversal crash probabilities of the round's own "
          "missions "
       << "(each under the explored parameters it flew, or under the fit of every training "
       << "traversal so far), with the exact Poisson-binomial central 95 % interval.\n\n";
  }

  // Held-out sides against each other.
  const bool have_after = sides.count("evaluate/fitted") > 0;
  const bool have_mis_set = sides.count("evaluate/mis-set") > 0;
  if (sides.count("evaluate/default") && !have_after) {
    md << "No held-out mission flew calibrated parameters: no round was accepted (last fit: "
       << EnumToString(fit.status) << ": " << fit.message << ").\n\n";
  }
  // Per held-out mission seed: crashed per side; per (seed, goal): time per side.
  std::map<std::string, std::map<std::string, bool>> crashed_by_seed;
  {
    const auto ph = missions.Strings("phase"), pa = missions.Strings("params"),
               seed = missions.Strings("mission_seed");
    const auto crashed = missions.Numbers("crashed");
    for (std::size_t i = 0; i < ph.size(); ++i) {
      if (ph[i] == "evaluate") crashed_by_seed[seed[i]][pa[i]] = crashed[i] != 0.0;
    }
  }
  std::vector<ClaimCheck> checks;
  auto compare = [&](const std::string& a, const std::string& b) {
    // b minus a.
    const Side& x = sides["evaluate/" + a];
    const Side& y = sides["evaluate/" + b];
    // The sides fly the same missions (seeds): the interval is Newcombe's for paired data.
    int both = 0, only_a = 0, only_b = 0, neither = 0;
    for (const auto& [seed, m] : crashed_by_seed) {
      if (!m.count(a) || !m.count(b)) continue;
      both += m.at(a) && m.at(b);
      only_a += m.at(a) && !m.at(b);
      only_b += !m.at(a) && m.at(b);
      neither += !m.at(a) && !m.at(b);
    }
    const Interval diff = PairedProportionDifferenceInterval(both, only_b, only_a, neither);
    std::vector<double> paired, base;
    for (const auto& [key, m] : goal_time) {
      if (m.count(a) && m.count(b)) {
        paired.push_back(m.at(b) - m.at(a));
        base.push_back(m.at(a));
      }
    }
    md << "- **" << b << " minus " << a << "**: crashed missions " << y.crashed << "/" << y.missions
       << " vs " << x.crashed << "/" << x.missions << ", difference " << FormatInterval(diff, 3)
       << " (Newcombe 95 %, paired by mission); both crashed " << both << ", only " << a << " "
       << only_a << ", only " << b << " " << only_b << ". Time per goal reached on both sides, "
       << b << " minus " << a << ": "
       << (paired.empty() ? std::string("-") : FormatInterval(MeanInterval(paired), 1) + " s")
       << " (" << paired.size() << " goals).\n";
    struct Result {
      ScaledInterval diff;  // the paired Newcombe interval at counts scaled by s
      Interval relative_time;
      std::int64_t missions, goals;
    } result{[n11 = double(both), n10 = double(only_b), n01 = double(only_a),
              n00 = double(neither)](double s) {
               return PairedProportionDifferenceInterval(s * n11, s * n10, s * n01, s * n00);
             },
             Interval{NAN, NAN, NAN}, x.missions + y.missions,
             static_cast<std::int64_t>(paired.size())};
    if (!paired.empty()) {
      double mean_base = 0.0;
      for (double v : base) mean_base += v / static_cast<double>(base.size());
      const Interval t = MeanInterval(paired);
      result.relative_time = {t.estimate / mean_base, t.low / mean_base, t.high / mean_base};
    }
    return result;
  };
  if (have_after || have_mis_set) md << "## Held-out missions\n\n";
  const double inf = std::numeric_limits<double>::infinity();
  if (have_after) {
    const auto fd = compare("default", "fitted");
    checks.push_back(
        CheckClaim("calibrated parameters crash at most 0.05 more often than the hand-set defaults",
                   fd.diff, ClaimRange{-inf, 0.05}, fd.missions, "missions",
                   "crashed missions, calibrated minus defaults, Newcombe paired 95 %", 3));
    checks.push_back(CheckClaim(
        "calibrated parameters take at most 10 % more time per goal reached than the defaults",
        fd.relative_time, ClaimRange{-inf, 0.10}, fd.goals, "paired goals",
        "mean paired time difference over the defaults' mean time on the same goals (normal 95 "
        "%)",
        3));
  }
  if (have_after && have_mis_set) {
    const auto fm = compare("mis-set", "fitted");
    checks.push_back(CheckClaim("from mis-set parameters, calibration lowers the crash rate",
                                fm.diff, ClaimRange{-inf, 0.0}, fm.missions, "missions",
                                "crashed missions, calibrated minus mis-set, Newcombe paired 95 %",
                                3));
  }
  if (have_mis_set) {
    const auto md_ = compare("default", "mis-set");
    checks.push_back(
        CheckClaim("mis-set parameters (p_n 0, zero prior) crash more than the "
                   "hand-set defaults",
                   md_.diff, ClaimRange{0.0, inf}, md_.missions, "missions",
                   "crashed missions, mis-set minus defaults, Newcombe paired 95 %", 3));
  }
  for (const ClaimCheck& c : checks) out.claims.push_back(AsClaim(c));
  if (!have_after) {
    out.claims.push_back({"calibration lowers the crash rate",
                          "no held-out mission with calibrated parameters", "not testable here"});
  }

  // The model each held-out side flew: its predicted crashes on the side's own missions.
  {
    std::vector<std::vector<std::string>> flown_rows;
    const auto ph = missions.Strings("phase"), pa = missions.Strings("params"),
               pn = missions.Strings("neighbour_risk"), prior = missions.Strings("height_prior");
    const std::vector<std::string> scale = missions.ColumnIndex("risk_scale") >= 0
                                               ? missions.Strings("risk_scale")
                                               : std::vector<std::string>{};
    std::map<std::string, RiskModelOptions> flown_options;
    for (std::size_t i = 0; i < ph.size(); ++i) {
      if (ph[i] != "evaluate") continue;
      RiskModelOptions o = fo.planner_form;
      if (!ParsePrior(prior[i], &o.height_prior)) continue;
      o.neighbour_risk = std::stod(pn[i]);
      if (i < scale.size()) o.risk_scale = std::stod(scale[i]);
      flown_options[pa[i]] = o;
    }
    cal::FitOptions planner_options = fo;
    planner_options.model = cal::RiskFitModel::kPlanner;
    planner_options.fit_risk_scale = true;  // the flown scale (1 when none was fitted)
    for (const auto& [params, o] : flown_options) {
      const LoopParameters p = ParametersFromRiskOptions(o, planner_options);
      CrashPrediction c;
      if (!PredictRecordCrashes(ParametersAsModel(p, planner_options),
                                Records(traversals, "evaluate", params), &c, &error)) {
        continue;
      }
      // Appended piece by piece, as in ToString(Cell) (core/types.cc): GCC 12's false -Wrestrict.
      std::string interval = "[";
      interval += std::to_string(c.low_95);
      interval += ", ";
      interval += std::to_string(c.high_95);
      interval += ']';
      flown_rows.push_back({params, p.Describe(), std::to_string(c.observed),
                            FormatFixed(c.expected, 2), interval, c.inside ? "yes" : "no"});
      if (params == "fitted" && phase == "all") {
        // The loop's final parameters, for `--phase evaluate --fitted-params calibrated.yaml`
        // (more held-out missions, sharded, with the same --seed: the same missions).
        std::ostringstream yaml;
        yaml << "# The calibrated parameters the held-out missions of this loop flew (after its "
             << "rounds; rounds.csv).\n# Fly more held-out missions with them: riskplan "
             << "experiment calibration --phase evaluate --fitted-params calibrated.yaml\n"
             << "neighbour_risk: " << Table::Cell(o.neighbour_risk)
             << "\nrisk_scale: " << Table::Cell(o.risk_scale)
             << (Param(in, "clearance") == "true" ? "\nobstacle_clearance: true" : "")
             << "\nheight_prior:\n  min_altitude_in_meters: [";
        for (std::size_t k = 0; k < o.height_prior.probability.size(); ++k) {
          yaml << (k ? ", " : "") << Table::Cell(o.height_prior.min_altitude_in_meters[k]);
        }
        yaml << "]\n  probability: [";
        for (std::size_t k = 0; k < o.height_prior.probability.size(); ++k) {
          yaml << (k ? ", " : "") << Table::Cell(o.height_prior.probability[k]);
        }
        yaml << "]\n";
        if (WriteText(in.out_dir + "/calibrated.yaml", yaml.str())) {
          md << "Wrote `calibrated.yaml` (the parameters the calibrated side flew).\n\n";
        }
      }
      if (params == "fitted") {
        out.claims.push_back(
            {"the calibrated model (the one the planner flew) predicts the crashes of its held-out "
             "missions",
             std::to_string(c.observed) + " observed, " + FormatFixed(c.expected, 2) +
                 " predicted, 95 % interval [" + std::to_string(c.low_95) + ", " +
                 std::to_string(c.high_95) + "] (exact Poisson-binomial)",
             c.inside ? "holds" : "does not hold"});
      }
    }
    if (!flown_rows.empty()) {
      md << "Predicted vs observed crashes of the model each held-out side flew (model `planner` "
         << "with the side's own parameters, on the side's own traversals):\n\n"
         << MarkdownTable(
                {"side", "parameters", "observed", "predicted", "95 % interval", "inside"},
                flown_rows)
         << "\n";
    }
  }

  // Held-out check: the fitted crash probabilities against the held-out default missions (the
  // same policy as the training, other seeds).
  if (fit.HasEstimate() && !held_rows.empty()) {
    md << "Held-out check: each model's predicted crashes (sum of per-traversal crash "
       << "probabilities) on the held-out missions flown with the defaults (the training "
       << "policy, other seeds), against the observed ones; z = (observed - predicted) / sd.\n\n";
    std::vector<std::vector<std::string>> check;
    for (const cal::FitSummary& f : fits) {
      if (!f.HasEstimate()) continue;
      double expected = 0.0, variance = 0.0;
      std::int64_t observed = 0;
      std::vector<cal::AggregatedRow> model_rows;
      cal::AggregateRecords(held, cal::AggregationEdges(f.options), &model_rows, &error);
      for (const cal::AggregatedRow& r : model_rows) {
        const double h = cal::PredictedCrashProbability(f, r);
        expected += h * r.traversals();
        variance += h * (1.0 - h) * r.traversals();
        observed += r.crashed;
      }
      const double z = variance > 0.0 ? (observed - expected) / std::sqrt(variance) : 0.0;
      check.push_back({std::string(EnumToString(f.options.model)), std::to_string(observed),
                       FormatFixed(expected, 2), FormatFixed(z, 2)});
      if (&f != &fit) continue;
      const std::string m = "model " + std::string(EnumToString(f.options.model)) +
                            " on held-out default missions: " + std::to_string(observed) +
                            " crashes observed, " + FormatFixed(expected, 2) +
                            " predicted (z = " + FormatFixed(z, 2) + ")";
      out.claims.push_back(
          {"the fitted per-cell crash probabilities (of the model the planner got) predict the "
           "crashes of "
           "held-out missions flown with the same parameters",
           m, std::abs(z) < cal::kNormalQuantile975 ? "holds" : "does not hold"});
    }
    md << MarkdownTable({"model", "observed", "predicted", "z"}, check) << "\n";
  }
  out.markdown = md.str();
  return out;
}

}  // namespace riskplan::experiments
