// `riskplan experiment selftest`: the framework's own check, cheap enough for tests. Each run
// draws `samples` uniform numbers from its own seed and records their mean; the summary tests the
// claim that the sample means are unbiased (the interval of their mean covers 1/2). The merge
// test (tests/experiments/experiment_framework_test.cc) compares shards with an unsharded run.
#include <chrono>
#include <random>

#include "riskplan/experiments/experiment_list.h"

namespace riskplan::experiments {

namespace {

void RunSelfTest(ExperimentContext& ctx) {
  const std::int64_t samples = ctx.Int("samples");
  if (samples < 1) throw ExperimentError("--samples must be >= 1");
  Table& table = ctx.table("samples", {{"seed"}, {"mean"}, {"maximum"}, {"seconds", true}});
  for (int run : ctx.MyRuns()) {
    const auto start = std::chrono::steady_clock::now();
    std::mt19937_64 rng(ctx.RunSeed(run));
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    double sum = 0.0, maximum = 0.0;
    for (std::int64_t i = 0; i < samples; ++i) {
      const double u = uniform(rng);
      sum += u;
      maximum = std::max(maximum, u);
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    AddRunRow(table, run,
              {Table::Cell(static_cast<std::int64_t>(ctx.RunSeed(run) >> 1)),
               Table::Cell(sum / static_cast<double>(samples)), Table::Cell(maximum),
               Table::Cell(seconds)});
    ctx.UnitDone();
  }
}

SummaryOutput SummariseSelfTest(const SummaryInput& input) {
  const CsvTable& table = input.tables.at("samples");
  const Interval mean = MeanInterval(table.Numbers("mean"));
  SummaryOutput out;
  out.markdown = "Runs: " + std::to_string(table.rows.size()) +
                 ", samples per run: " + input.parameters.at("samples") + ".\n";
  const bool covers = mean.low <= 0.5 && 0.5 <= mean.high;
  out.claims.push_back({"the mean of uniform(0,1) samples is 1/2",
                        "mean of run means " + FormatInterval(mean, 4),
                        covers ? "holds" : "does not hold (at 95 %, expected in 1 of 20 seeds)"});
  return out;
}

}  // namespace

Experiment MakeSelfTestExperiment() {
  Experiment e;
  e.name = "selftest";
  e.description = "the framework's own check: seeded uniform samples per run, merged shards";
  e.default_runs = 20;
  e.quick_runs = 6;
  e.parameters = {{"samples", ParameterSpec::Type::kInt, "1000", "uniform samples per run"}};
  e.run = RunSelfTest;
  e.summarise = SummariseSelfTest;
  return e;
}

}  // namespace riskplan::experiments
