// bench_bound: what the error bound's walk alone costs (generator/bound),
// per scene: error_bounds(plan, held, spread) over the built-in spread, as
// `phongc build` runs it for the P1401 check (and "auto" for each candidate
// it tries). The plan is the one `phongc build SCENE` makes (the scene's
// "precision", else fp32; "auto"'s choice), or each tier with --all-tiers.
// Thread CPU time of one call, one untimed call first, the median of the
// repetitions, which are interleaved over the scenes so that drift in the
// machine's speed touches them alike.
//
// bench_bound [SCENE.json...] [--repetitions R] [--all-tiers] [--csv FILE]
// (without scenes: every examples/*.json)
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_report.h"
#include "bound/bound.h"
#include "compare/spread.h"
#include "load/load.h"
#include "pipeline/choose.h"
#include "pipeline/pipeline.h"

namespace phongc::bench {
namespace {

namespace fs = std::filesystem;

struct Options {
  std::vector<std::string> scenes;
  int repetitions = 15;
  bool all_tiers = false;
  std::string csv;
};

struct Walk {
  std::string scene, plan;
  Scene held;
  Plan walked;
  std::vector<Sample> samples;
  Timed timed;
};

double thread_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The plans of one scene: the build's, or every tier's.
std::vector<std::pair<std::string, Plan>> plans_of(const Scene& scene, bool all_tiers) {
  std::vector<std::pair<std::string, Plan>> out;
  if (!all_tiers) {
    if (scene.accuracy_goal) {
      if (auto plan = choose_plan(scene, *scene.accuracy_goal))
        out.emplace_back(fmt::format("auto: {}", name(plan->precision)), std::move(*plan));
      return out;
    }
    AnalysisOptions options;
    options.precision = scene.precision.value_or(Precision::Fp32);
    if (auto plan = analyse(scene, options)) out.emplace_back(std::string(name(options.precision)), std::move(*plan));
    return out;
  }
  for (Precision p : kPrecisions) {
    AnalysisOptions options;
    options.precision = p;
    if (auto plan = analyse(scene, options)) out.emplace_back(std::string(name(p)), std::move(*plan));
  }
  return out;
}

std::vector<fs::path> scene_paths(const Options& options) {
  std::vector<fs::path> out(options.scenes.begin(), options.scenes.end());
  if (!out.empty()) return out;
  for (const auto& entry : fs::directory_iterator(fs::path(PHONGC_SOURCE_DIR) / "examples"))
    if (entry.path().extension() == ".json") out.push_back(entry.path());
  std::sort(out.begin(), out.end());
  return out;
}

int run(const Options& options) {
  const RunRecord record;
  std::vector<Walk> walks;
  for (const fs::path& path : scene_paths(options)) {
    auto scene = load_scene_file(path);
    if (!scene) {
      fmt::print(stderr, "bench_bound: {}\n", format(scene.errors()));
      return 1;
    }
    for (auto& [label, plan] : plans_of(*scene, options.all_tiers))
      walks.push_back({path.stem().string(), label, held_by(*scene, plan), plan, sample_spread(*scene), {}});
  }
  std::vector<Timed*> entries;
  for (Walk& w : walks) {
    (void)error_bounds(w.walked, w.held, w.samples);  // Untimed: first touches.
    entries.push_back(&w.timed);
  }
  std::size_t checksum = 0;  // Keeps the result observable.
  time_interleaved(entries, options.repetitions, [&](std::size_t i, int) -> Measurement {
    const double start = thread_seconds();
    checksum += error_bounds(walks[i].walked, walks[i].held, walks[i].samples).size();
    return thread_seconds() - start;
  });

  fmt::print(
      "The error bound's walk (error_bounds over the built-in spread, graph lowering included), "
      "thread CPU time, median of {} interleaved repetitions\n",
      options.repetitions);
  fmt::print("{}\n\n", record.host());
  Table table({{"scene", "scene"},
               {"plan", "plan"},
               {"samples", "samples", Align::Right},
               {"walk ms (median)", "median_ms", Align::Right},
               {"min", "min_ms", Align::Right},
               {"max", "max_ms", Align::Right},
               {"us per sample", "us_per_sample", Align::Right}});
  double total = 0;
  for (const Walk& w : walks) {
    std::vector<Cell> cells = {w.scene, w.plan, std::to_string(w.samples.size())};
    add_spread_cells(cells, w.timed.spread(), 1e3, 2, 4);
    const double per_sample = w.timed.spread().median * 1e6 / static_cast<double>(w.samples.size());
    cells.push_back({fmt::format("{:.2f}", per_sample), fmt::format("{:.4f}", per_sample)});
    table.add(std::move(cells));
    total += w.timed.spread().median;
  }
  const double mean_ms = walks.empty() ? 0 : total * 1e3 / static_cast<double>(walks.size());
  table.add({"mean per scene", "", "", {fmt::format("{:.2f}", mean_ms), fmt::format("{:.4f}", mean_ms)}});
  fmt::print("{}", table.markdown());
  fmt::print("\n{} ({} bounds computed)\n", record.total(), checksum);
  if (!options.csv.empty() && !write_file(options.csv, table.csv(), "bench_bound")) return 1;
  return 0;
}

void add_options(CLI::App& app, Options& options) {
  app.add_option("scenes", options.scenes, "Scene files (default: every examples/*.json)");
  add_bounded(app, "--repetitions", options.repetitions, 1, 1000, "Timed calls of each scene, interleaved");
  app.add_flag("--all-tiers", options.all_tiers, "Each scene in fp16, fp32 and fp64, not only the plan it builds");
  add_csv_option(app, options.csv);
}

}  // namespace
}  // namespace phongc::bench

int main(int argc, char** argv) {
  return phongc::bench::bench_main(argc, argv, "Times the error bound's walk over the built-in spread, per scene",
                                   phongc::bench::add_options, phongc::bench::run);
}
