// bench_accuracy: what each precision tier and algorithm variant costs and
// what it buys. For every scene x tier (fp16, fp32, fp64) x variant it
//   - runs the probe over the built-in spread (compare/spread.h) through
//     verify(), and measures its error against the 113-bit oracle at the
//     values the tier holds (compare/metrics.h), with verify's verdict: the
//     tier's tolerance and the propagated bound, as `phongc check` judges;
//   - times phongc's build of the probe and the driver's compile of its
//     pipeline when verify() runs it, on a device opened with the driver's
//     disk cache off (bench_report.h ProbeRunners: a cold compile, run/timing.h
//     PipelineCreation), and the same creation again in each pass;
//   - times the probe verify built, with the values it packed, on a second
//     device over N samples, with the disk cache as the environment sets it:
//     warm-up, then the median
//     of R timed dispatches; that in P passes over all rows, reporting the
//     lowest of the P medians. The machine this runs on is shared: another
//     process busy on one of lavapipe's cores halves its throughput for as
//     long as it runs (seen as whole stretches of rows 2x slower in one pass
//     and not in the next), and interleaving the passes lets each row find a
//     quiet moment.
// Variants: auto (the analysis's choices), pow (builtin pow), stable
// (exp/log1p of |R-V|^2/2), plain-normalize (v * inversesqrt(dot(v, v))),
// compensated (Kahan sums); fp16 also all-half (the specular factor in half
// too, where auto computes it in fp32: docs/accuracy.md).
//
// bench_accuracy [SCENE.json...] [--samples N] [--repetitions R] [--csv FILE] [--markdown FILE]
//                [--device NAME] [--passes P]
// Without scenes: examples/studio.json, examples/lantern_row.json, examples/textured.json.
// The plot and the Pareto front come from the CSV: bench/plot_accuracy.py
// (matplotlib) draws the one and prints the other; the report ends with the
// command.
#include <fmt/format.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "analyse/plan.h"
#include "bench_report.h"
#include "bench_support.h"
#include "compare/metrics.h"
#include "compare/spread.h"
#include "load/load.h"
#include "pipeline/pipeline.h"
#include "run/run.h"
#include "values/values.h"

#ifndef PHONGC_SOURCE_DIR
#define PHONGC_SOURCE_DIR "."
#endif

namespace phongc::bench {
namespace {

// 1M samples: on lavapipe (2 cores) the slowest probe here takes about 50 ms
// a dispatch, so the default run of 48 rows stays well under a minute.
constexpr std::size_t kDefaultSamples = std::size_t{1} << 20;
constexpr int kWarmup = 2;

struct Variant {
  const char* name;
  AnalysisOptions options;                       // Precision filled in per tier.
  std::optional<Precision> only = std::nullopt;  // A variant of one tier's: the rest would repeat auto.
  bool applies_to(Precision tier) const { return !only || *only == tier; }
};

const std::vector<Variant>& variants() {
  using Power = AnalysisOptions::PowerForm;
  static const std::vector<Variant> all = {
      {"auto", {}},
      {"pow", {.power = Power::Builtin}},
      {"stable", {.power = Power::Stable}},
      {"plain-normalize", {.normalize = NormalizeForm::Plain}},
      {"compensated", {.sum = SumForm::Compensated}},
      {"all-half", {.mixed = AnalysisOptions::Mixed::None}, Precision::Fp16},
  };
  return all;
}

struct Row {
  std::string scene, tier, variant;
  std::string power;                   // The specular power form of the plan.
  std::optional<std::string> failure;  // Set when the row could not be measured.
  ErrorMetrics errors;
  Comparison comparison;
  Verdict verdict;
  // What is timed: the probe verify() built and ran, and its values.
  std::vector<std::uint32_t> spirv;
  std::vector<std::byte> values;
  probe_abi::ColorFormat color_format = probe_abi::ColorFormat::Float32;
  double build_s = 0;                        // phongc's build of the probe.
  std::optional<PipelineCreation> creation;  // When verify() ran it.
  std::vector<double> repeat_compile_s;      // The driver's compile in each pass (create + first use).
  Timed passes;                              // One median per pass; the lowest is reported.
  double min_s = 0, max_s = 0;               // The extremes of every timed dispatch.
};

struct Options {
  std::vector<std::string> scene_files;
  std::size_t samples = kDefaultSamples;
  int repetitions = 5;
  int passes = 3;
  std::string csv, markdown, device;
};

// The progress line: redrawn in place on a terminal, one line per row elsewhere.
class Progress {
 public:
  explicit Progress(std::size_t total) : total_(total), tty_(isatty(fileno(stderr)) != 0) {}
  void show(std::size_t done, const std::string& what) {
    constexpr std::size_t kWidth = 20;
    const std::size_t filled = total_ ? done * kWidth / total_ : kWidth;
    const std::string bar = std::string(filled, '#') + std::string(kWidth - filled, '.');
    if (tty_) {
      fmt::print(stderr, "\r\033[K[{}] {}/{} {}", bar, done, total_, what);
      std::fflush(stderr);
    }
  }
  // A finished row: on a terminal the bar moves on; elsewhere one line.
  void row(std::size_t done, const std::string& what, const std::string& result) {
    if (tty_) {
      show(done, what);
    } else {
      fmt::print(stderr, "[{}/{}] {}: {}\n", done, total_, what, result);
    }
  }
  void message(const std::string& text) {
    if (tty_) fmt::print(stderr, "\r\033[K");
    fmt::print(stderr, "{}\n", text);
  }
  void finish() {
    if (tty_) fmt::print(stderr, "\n");
  }

 private:
  std::size_t total_;
  bool tty_;
};

// Analyses and verifies one row; a failure is recorded in it.
Row prepare(const Scene& scene, Precision tier, const Variant& variant, const std::vector<Sample>& spread,
            ProbeRunner& runner) {
  Row row;
  row.scene = scene.name;
  row.tier = std::string(name(tier));
  row.variant = variant.name;
  AnalysisOptions analysis = variant.options;
  analysis.precision = tier;
  auto plan = analyse(scene, analysis);
  if (!plan) {
    row.failure = "analyse: " + first_line(plan.errors());
    return row;
  }
  row.power = power_name(plan->specular_power);

  auto [probe, build_s] = time_of([&] { return build_shader(*plan, ShaderStage::Compute, BuildOptions{}); });
  if (!probe) {
    row.failure = "build: " + first_line(probe.errors());
    return row;
  }
  row.build_s = build_s;
  auto verification = verify_probe(scene, *plan, std::move(*probe), spread, runner);
  if (!verification) {
    row.failure = "verify: " + first_line(verification.errors());
    return row;
  }
  row.errors = measure_errors(verification->colors, verification->reference, format_of(tier));
  row.comparison = verification->comparison;
  row.verdict = verdict_of(*verification);
  row.spirv = std::move(verification->probe.spirv);
  row.values = std::move(verification->values);
  row.color_format = verification->color_format;
  row.creation = verification->pipeline_creation;
  return row;
}

// One pass's timing of a prepared row: the median of its dispatches.
Measurement time_pass(Row& row, const std::vector<Sample>& timed, ProbeRunner& runner, const Options& options,
                      Clocks& clocks) {
  auto timing = runner.time_dispatches(row.spirv, timed, row.values, kWarmup, options.repetitions, row.color_format);
  if (!timing) return "timing: " + first_line(timing.errors());
  clocks.add(timing->clock);
  row.repeat_compile_s.push_back(timing->pipeline_creation.total_seconds());
  const Spread spread = spread_of(timing->seconds);
  const bool first = row.passes.seconds.empty();
  row.min_s = first ? spread.min : std::min(row.min_s, spread.min);
  row.max_s = first ? spread.max : std::max(row.max_s, spread.max);
  return spread.median;
}

double best_s(const Row& r) { return r.passes.spread().min; }
double ms_per_million(double seconds, std::size_t samples) { return seconds * 1e9 / static_cast<double>(samples); }

Table table_of(const std::vector<Row>& rows, std::size_t timed_samples, const DriverShaderCache& cache) {
  std::vector<Column> columns = {
      {"scene", "scene"},
      {"tier", "tier"},
      {"variant", "variant"},
      {"power", "power"},
      {"max rel", "max_rel", Align::Right},
      {"p99.9 rel", "p999_rel", Align::Right},
      {"median rel", "median_rel", Align::Right},
      {"max ulp", "max_ulp", Align::Right},
      {"max lsb8", "max_lsb8", Align::Right},
      {"off-by-one samples", "off_by_one_code", Align::Right},
      {"non-finite", "non_finite", Align::Right},
      {"", "spread_samples"},
      {"", "tolerance_failures"},
      {"worst of tolerance", "worst_ratio", Align::Right},
      {"", "best_pass_median_ms"},
      {"", "min_ms"},
      {"", "max_ms"},
      {"ms per 1M samples", "ms_per_1M", Align::Right},
      {"samples/s", "samples_per_s", Align::Right},
      {"", "pass_medians_ms"},
      {"build ms", "build_ms", Align::Right},
  };
  for (Column& c : compile_columns()) columns.push_back(std::move(c));
  columns.push_back({"", "repeat_compile_ms"});
  for (Column& c : verdict_columns()) columns.push_back(std::move(c));
  columns.push_back({"", "status"});
  const std::size_t column_count = columns.size();
  Table table(std::move(columns));
  for (const Row& r : rows) {
    std::vector<Cell> cells = {r.scene, r.tier, r.variant, r.power};
    if (r.failure) {
      add_failure_cells(cells, *r.failure, column_count - cells.size() - 1);
      cells.push_back(status_cell(r.failure));
      table.add(std::move(cells));
      continue;
    }
    const ErrorMetrics& e = r.errors;
    const auto number = [](const char* shown, const char* csv, double v) {
      return Cell(fmt::format(fmt::runtime(shown), v), fmt::format(fmt::runtime(csv), v));
    };
    cells.push_back(number("{:.2e}", "{:.6e}", e.max_rel));
    cells.push_back(number("{:.2e}", "{:.6e}", e.p999_rel));
    cells.push_back(number("{:.2e}", "{:.6e}", e.median_rel));
    cells.push_back(number("{:.3g}", "{:.6g}", e.max_ulp));
    cells.push_back(number("{:.3g}", "{:.6g}", e.max_lsb8));
    cells.push_back(std::to_string(e.off_by_one_code));
    cells.push_back(std::to_string(e.non_finite));
    cells.push_back(std::to_string(e.samples));
    cells.push_back(std::to_string(r.comparison.failures));
    cells.push_back(number("{:.2g}", "{:.6g}", r.comparison.worst_ratio));
    const double best = best_s(r);
    std::string passes;
    for (double t : r.passes.seconds) passes += fmt::format("{}{:.3f}", passes.empty() ? "" : " ", t * 1e3);
    for (double ms : {best * 1e3, r.min_s * 1e3, r.max_s * 1e3}) cells.push_back(Cell("", fmt::format("{:.6f}", ms)));
    cells.push_back(number("{:.1f}", "{:.6f}", ms_per_million(best, timed_samples)));
    cells.push_back(number("{:.3e}", "{:.6e}", static_cast<double>(timed_samples) / best));
    cells.push_back(Cell("", passes));
    cells.push_back(ms_cell(r.build_s));
    add_compile_cells(cells, r.creation, cache);
    cells.push_back(Cell("", r.repeat_compile_s.empty() ? "" : ms_cell(median(r.repeat_compile_s)).csv));
    add_verdict_cells(cells, r.verdict);
    // plot_accuracy.py leaves out rows whose status starts "failed": a row
    // outside its bound was still measured, and is plotted.
    cells.push_back(Cell("", r.verdict.passed ? "ok" : "check: " + describe(r.verdict)));
    table.add(std::move(cells));
  }
  return table;
}

int run(const Options& options) {
  const RunRecord record;
  std::vector<std::string> files = options.scene_files;
  if (files.empty()) {
    for (const char* f : {"examples/studio.json", "examples/lantern_row.json", "examples/textured.json"})
      files.push_back((std::filesystem::path(PHONGC_SOURCE_DIR) / f).string());
  }
  std::vector<Scene> scenes;
  for (const auto& file : files) {
    auto scene = load_scene_file(file);
    if (!scene) {
      fmt::print(stderr, "{}\n", format(scene.errors()));
      return 2;
    }
    if (!scene->runtime.values_given) {
      fmt::print(stderr, "bench_accuracy: {}: a light list gives only its count; the benchmark needs values\n", file);
      return 2;
    }
    scenes.push_back(std::move(*scene));
  }

  auto runners = open_probe_runners(options.device);
  if (!runners) {
    fmt::print(stderr, "bench_accuracy: no Vulkan device: {}\n", format(runners.errors()));
    return 1;
  }
  const std::vector<Sample> timed = timing_samples(options.samples);
  for (Precision tier : kPrecisions) {
    AnalysisOptions analysis;
    analysis.precision = tier;
    (void)warm_up_probe(analysis, {runners->compile.get()});
  }

  // Every row verified first; then the passes, each timing every row.
  std::vector<Row> rows;
  std::size_t spread_samples = 0;
  std::size_t row_count = 0;
  for (Precision tier : kPrecisions)
    for (const Variant& v : variants()) row_count += scenes.size() * (v.applies_to(tier) ? 1 : 0);
  Progress progress(row_count * static_cast<std::size_t>(options.passes + 1));
  std::size_t done = 0;
  for (const Scene& scene : scenes) {
    const std::vector<Sample> spread = sample_spread(scene);
    spread_samples = std::max(spread_samples, spread.size());
    for (Precision tier : kPrecisions) {
      for (const Variant& v : variants()) {
        if (!v.applies_to(tier)) continue;
        const std::string what = fmt::format("verify {} {} {}", scene.name, name(tier), v.name);
        progress.show(done, what);
        rows.push_back(prepare(scene, tier, v, spread, *runners->compile));
        const Row& r = rows.back();
        if (r.failure) progress.message(fmt::format("  {}: FAILED: {}", what, *r.failure));
        progress.row(
            ++done, what,
            r.failure ? "failed" : fmt::format("max rel {:.2e}, check {}", r.errors.max_rel, describe(r.verdict)));
      }
    }
  }
  std::vector<Timed*> entries;
  for (Row& r : rows) {
    if (r.failure) r.passes.failure = r.failure;
    entries.push_back(&r.passes);
  }
  // Half a second of untimed dispatches before anything is timed (after the
  // rows' verification, whose pipeline creations are the first of each probe).
  if (auto plan = analyse(scenes.front())) {
    if (auto probe = build_shader(*plan, ShaderStage::Compute, BuildOptions{}); probe && plan->block.empty())
      warm_up(std::chrono::milliseconds(500),
              [&] { return bool(runners->timed->time_dispatches(probe->spirv, timed, {}, 0, 1)); });
  }
  Clocks clocks;
  time_interleaved(entries, options.passes, [&](std::size_t i, int pass) -> Measurement {
    Row& r = rows[i];
    const std::string what = fmt::format("pass {}/{} {} {} {}", pass + 1, options.passes, r.scene, r.tier, r.variant);
    progress.show(done, what);
    Measurement m = time_pass(r, timed, *runners->timed, options, clocks);
    if (const auto* failure = std::get_if<std::string>(&m)) {
      r.failure = *failure;
      progress.message(fmt::format("  {}: FAILED: {}", what, *failure));
    }
    progress.row(++done, what,
                 r.failure ? "failed"
                           : fmt::format("{:.1f} ms per 1M samples this pass",
                                         ms_per_million(std::get<double>(m), timed.size())));
    return m;
  });
  progress.finish();

  std::string md;
  md += fmt::format(
      "Device: {}; clock: {}; N = {} samples; warm-up {} dispatches, then the median of {} timed dispatches; "
      "{} passes over all rows, the lowest pass median reported\n",
      runners->timed->device_name(), clocks.text(), options.samples, kWarmup, options.repetitions, options.passes);
  md += record.host() + "\n";
  md += driver_cache_line(*runners) +
        "; build ms = phongc's build of the probe (emit, compile, optimise, validate), wall clock; before any row, "
        "one untimed build and pipeline in each tier of a scene no row has, so that no row pays what a process "
        "does once (glslang's built-in tables, the driver's start); the CSV's "
        "repeat_compile_ms is the median of the same creation again in each pass, on the timed device\n";
  md += fmt::format(
      "Errors: the built-in spread (up to {} samples per scene) against the 113-bit oracle at the values each tier "
      "holds; ulp in the tier's format; lsb8 = error on an 8-bit target in codes; worst of tolerance = the largest "
      "error / the tier's tolerance; check = verify's verdict, as `phongc check` judges: within the tolerance and "
      "the propagated bound (worst of bound: the largest error / bound)\n\n",
      spread_samples);
  const Table table = table_of(rows, timed.size(), runners->compile->driver_shader_cache());
  md += table.markdown();
  const std::string script = (std::filesystem::path(PHONGC_SOURCE_DIR) / "bench" / "plot_accuracy.py").string();
  md += options.csv.empty()
            ? fmt::format("\nPlot and Pareto front: write the rows with --csv FILE, then python3 {} FILE PLOT.png\n",
                          script)
            : fmt::format("\nPlot and Pareto front: python3 {} {} PLOT.png\n", script, options.csv);
  md += "\n" + record.total() + "\n";
  fmt::print("{}", md);

  int status = std::any_of(rows.begin(), rows.end(), [](const Row& r) { return r.failure.has_value(); }) ? 1 : 0;
  if (!options.markdown.empty() && !write_file(options.markdown, md, "bench_accuracy")) status = 1;
  if (!options.csv.empty() && !write_file(options.csv, table.csv(), "bench_accuracy")) status = 1;
  return status;
}

void add_options(CLI::App& app, Options& options) {
  app.add_option("scenes", options.scene_files,
                 "Scene files (default: examples/studio.json, lantern_row.json, textured.json)")
      ->check(CLI::ExistingFile);
  add_bounded(app, "--samples", options.samples, std::size_t{1}, std::size_t{1} << 26, "Samples per timed dispatch");
  add_bounded(app, "--repetitions", options.repetitions, 5, 1000, "Timed dispatches; the median is reported");
  add_csv_option(app, options.csv);
  app.add_option("--markdown", options.markdown, "Also write the report (as printed) to this file");
  add_bounded(app, "--passes", options.passes, 1, 100,
              "Time every row this many times, interleaved, and report the lowest median (shared machines)");
  add_device_option(app, options.device);
}

}  // namespace
}  // namespace phongc::bench

int main(int argc, char** argv) {
  return phongc::bench::bench_main(argc, argv, "Accuracy against time of every precision tier and algorithm variant",
                                   phongc::bench::add_options, phongc::bench::run);
}
