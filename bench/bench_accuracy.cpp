// bench_accuracy: what each precision tier and algorithm variant costs and
// what it buys. For every scene x tier (fp16, fp32, fp64) x variant it
//   - runs the probe over the built-in spread (compare/spread.h) through
//     verify(), and measures its error against the 113-bit oracle at the
//     values the tier holds (compare/metrics.h), noting whether the tier's
//     tolerance holds;
//   - times it on the Vulkan device over N samples: warm-up, then the median
//     of R timed dispatches; that in P passes over all rows, reporting the
//     lowest of the P medians. The machine this runs on is shared: another
//     process busy on one of lavapipe's cores halves its throughput for as
//     long as it runs (seen as whole stretches of rows 2x slower in one pass
//     and not in the next), and interleaving the passes lets each row find a
//     quiet moment.
// Variants: auto (the analysis's choices), pow (builtin pow), stable
// (exp/log1p of |R-V|^2/2), plain-normalize (v * inversesqrt(dot(v, v))),
// compensated (Kahan sums).
//
// bench_accuracy [SCENE.json...] [--samples N] [--repetitions R] [--csv FILE] [--markdown FILE]
//                [--device NAME] [--passes P]
// Without scenes: examples/studio.json, examples/lantern_row.json, examples/textured.json.
// The plot and the Pareto front come from the CSV: bench/plot_accuracy.py
// (matplotlib) draws the one and prints the other; the report ends with the
// command.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "bench_support.h"
#include "analyse/plan.h"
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

using bench::first_line;
using bench::median;
using bench::timing_samples;

// 1M samples: on lavapipe (2 cores) the slowest probe here takes about 50 ms
// a dispatch, so the default run of 45 rows stays well under a minute.
constexpr std::size_t kDefaultSamples = std::size_t{1} << 20;
constexpr int kWarmup = 2;

struct Variant {
  const char* name;
  AnalysisOptions options;  // Precision filled in per tier.
};

const std::vector<Variant>& variants() {
  using Power = AnalysisOptions::PowerForm;
  static const std::vector<Variant> all = {
      {"auto", {}},
      {"pow", {.power = Power::Builtin}},
      {"stable", {.power = Power::Stable}},
      {"plain-normalize", {.normalize = NormalizeForm::Plain}},
      {"compensated", {.sum = SumForm::Compensated}},
  };
  return all;
}

constexpr std::array kTiers = {Precision::Fp16, Precision::Fp32, Precision::Fp64};

Format format_of(Precision p) {
  return p == Precision::Fp16 ? Format::Float16 : p == Precision::Fp32 ? Format::Float32 : Format::Float64;
}

const char* power_name(SpecularPower p) {
  switch (p) {
    case SpecularPower::One: return "one";
    case SpecularPower::Linear: return "linear";
    case SpecularPower::Chain: return "chain";
    case SpecularPower::Pow: return "pow";
    case SpecularPower::Stable: return "stable";
    case SpecularPower::Uniform: return "uniform";
  }
  return "?";
}




struct Row {
  std::string scene, tier, variant;
  std::string power;                   // The specular power form of the plan.
  std::optional<std::string> failure;  // Set when the row could not be measured.
  ErrorMetrics errors;
  Comparison comparison;
  // What is timed, kept for the later passes.
  std::vector<std::uint32_t> spirv;
  std::vector<std::byte> values;
  probe_abi::ColorFormat color_format = probe_abi::ColorFormat::Float32;
  std::vector<double> pass_medians_s;  // One per pass.
  double median_s = 0, min_s = 0, max_s = 0;  // The lowest pass median; extremes of every timed dispatch.
  double ms_per_million = 0, samples_per_s = 0;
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

// Analyses, verifies and builds one row; a failure is recorded in it.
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

  auto verification = verify(scene, *plan, spread, runner, BuildOptions{});
  if (!verification) {
    row.failure = "verify: " + first_line(verification.errors());
    return row;
  }
  row.errors = measure_errors(verification->colors, verification->reference, format_of(tier));
  row.comparison = verification->comparison;

  auto shader = build_shader(*plan, ShaderStage::Compute, BuildOptions{});
  if (!shader) {
    row.failure = "build: " + first_line(shader.errors());
    return row;
  }
  std::vector<std::byte> values;
  if (!plan->block.empty()) {
    auto packed = pack_values(plan->block, scene);
    if (!packed) {
      row.failure = "pack_values: " + first_line(packed.errors());
      return row;
    }
    row.values = std::move(*packed);
  }
  row.spirv = std::move(shader->spirv);
  row.color_format = tier == Precision::Fp64 ? probe_abi::ColorFormat::Float64 : probe_abi::ColorFormat::Float32;
  return row;
}

// One pass of timing for a prepared row.
void time_row(Row& row, const std::vector<Sample>& timed, ProbeRunner& runner, const Options& options,
              std::set<std::string>& clocks) {
  auto timing = runner.time_dispatches(row.spirv, timed, row.values, kWarmup, options.repetitions, row.color_format);
  if (!timing) {
    row.failure = "timing: " + first_line(timing.errors());
    return;
  }
  clocks.insert(timing->clock);
  const auto [lo, hi] = std::minmax_element(timing->seconds.begin(), timing->seconds.end());
  const bool first = row.pass_medians_s.empty();
  row.pass_medians_s.push_back(median(timing->seconds));
  row.median_s = *std::min_element(row.pass_medians_s.begin(), row.pass_medians_s.end());
  row.min_s = first ? *lo : std::min(row.min_s, *lo);
  row.max_s = first ? *hi : std::max(row.max_s, *hi);
  row.ms_per_million = row.median_s * 1e3 * 1e6 / static_cast<double>(timed.size());
  row.samples_per_s = static_cast<double>(timed.size()) / row.median_s;
}

std::string check_cell(const Row& r) {
  if (r.comparison.passed()) return fmt::format("pass ({:.2g}x)", r.comparison.worst_ratio);
  return fmt::format("FAIL {}/{} ({:.3g}x)", r.comparison.failures, r.comparison.samples, r.comparison.worst_ratio);
}

int run(const Options& options) {
  const auto started = std::chrono::steady_clock::now();
  const std::string load_at_start = load_average();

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

  auto runner = ProbeRunner::open(options.device);
  if (!runner) {
    fmt::print(stderr, "bench_accuracy: no Vulkan device: {}\n", format(runner.errors()));
    return 1;
  }
  const std::vector<Sample> timed = timing_samples(options.samples);

  // Warm the device (bench_variants measured the first dispatches after it
  // opens as up to 1.6x slower): half a second of untimed dispatches.
  if (auto plan = analyse(scenes.front())) {
    if (auto probe = build_shader(*plan, ShaderStage::Compute, BuildOptions{}); probe && plan->block.empty()) {
      const auto start = std::chrono::steady_clock::now();
      while (std::chrono::steady_clock::now() - start < std::chrono::milliseconds(500))
        if (!(*runner)->time_dispatches(probe->spirv, timed, {}, 0, 1)) break;
    }
  }

  std::vector<Row> rows;
  std::set<std::string> clocks;
  std::size_t spread_samples = 0;
  const std::size_t row_count = scenes.size() * kTiers.size() * variants().size();
  Progress progress(row_count * static_cast<std::size_t>(options.passes));
  std::size_t done = 0;
  // Pass 1 verifies and builds each row, then times it; later passes only time.
  for (int pass = 1; pass <= options.passes; ++pass) {
    std::size_t index = 0;
    for (const Scene& scene : scenes) {
      const std::vector<Sample> spread = pass == 1 ? sample_spread(scene) : std::vector<Sample>{};
      spread_samples = std::max(spread_samples, spread.size());
      for (Precision tier : kTiers) {
        for (const Variant& v : variants()) {
          const std::string what = fmt::format("pass {}/{} {} {} {}", pass, options.passes, scene.name, name(tier), v.name);
          progress.show(done, what);
          if (pass == 1) rows.push_back(prepare(scene, tier, v, spread, **runner));
          Row& r = rows[index++];
          if (!r.failure) {
            time_row(r, timed, **runner, options, clocks);
            if (r.failure) progress.message(fmt::format("  {}: FAILED: {}", what, *r.failure));
          } else if (pass == 1) {
            progress.message(fmt::format("  {}: FAILED: {}", what, *r.failure));
          }
          progress.row(++done, what,
                       r.failure ? "failed"
                                 : fmt::format("max rel {:.2e}, {:.1f} ms per 1M samples this pass, check {}",
                                               r.errors.max_rel, r.pass_medians_s.back() * 1e9 /
                                                   static_cast<double>(timed.size()), check_cell(r)));
        }
      }
    }
  }
  progress.finish();
  const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  std::string clock;
  for (const auto& c : clocks) clock += (clock.empty() ? "" : " / ") + c;
  if (clock.empty()) clock = "none (nothing timed)";
  std::string md;
  md += fmt::format(
      "Device: {}; clock: {}; N = {} samples; warm-up {} dispatches, then the median of {} timed dispatches; "
      "{} passes over all rows, the lowest pass median reported\n",
      (*runner)->device_name(), clock, options.samples, kWarmup, options.repetitions, options.passes);
  md += fmt::format("Host: {} hardware threads; 1-minute load average {} at start, {} at end\n",
                    std::thread::hardware_concurrency(), load_at_start, load_average());
  md += fmt::format(
      "Errors: the built-in spread (up to {} samples per scene) against the 113-bit oracle at the values each tier "
      "holds; ulp in the tier's format; lsb8 = error on an 8-bit target in codes; check = verify's tolerance "
      "(worst error / tolerance)\n\n",
      spread_samples);
  md += "| scene | tier | variant | power | max rel | p99.9 rel | median rel | max ulp | max lsb8 | off-by-one "
        "samples | non-finite | check | ms per 1M samples | samples/s |\n";
  md += "|---|---|---|---|--:|--:|--:|--:|--:|--:|--:|---|--:|--:|\n";
  bool any_failed = false;
  for (const Row& r : rows) {
    if (r.failure) {
      any_failed = true;
      md += fmt::format("| {} | {} | {} | {} | failed: {} | | | | | | | | | |\n", r.scene, r.tier, r.variant,
                        r.power, *r.failure);
      continue;
    }
    const ErrorMetrics& e = r.errors;
    md += fmt::format("| {} | {} | {} | {} | {:.2e} | {:.2e} | {:.2e} | {:.3g} | {:.3g} | {} | {} | {} | {:.1f} | "
                      "{:.3e} |\n",
                      r.scene, r.tier, r.variant, r.power, e.max_rel, e.p999_rel, e.median_rel, e.max_ulp,
                      e.max_lsb8, e.off_by_one_code, e.non_finite, check_cell(r), r.ms_per_million,
                      r.samples_per_s);
  }
  const std::string script = (std::filesystem::path(PHONGC_SOURCE_DIR) / "bench" / "plot_accuracy.py").string();
  md += options.csv.empty()
            ? fmt::format("\nPlot and Pareto front: write the rows with --csv FILE, then python3 {} FILE PLOT.png\n",
                          script)
            : fmt::format("\nPlot and Pareto front: python3 {} {} PLOT.png\n", script, options.csv);
  md += fmt::format("\nTotal run time: {:.1f} s\n", total_s);
  fmt::print("{}", md);

  int status = any_failed ? 1 : 0;
  auto write = [&](const std::string& path, const std::string& bytes, std::ios::openmode mode) {
    std::ofstream out(path, mode);
    out << bytes;
    if (!out) {
      fmt::print(stderr, "bench_accuracy: could not write {}\n", path);
      status = 1;
    }
  };
  if (!options.markdown.empty()) write(options.markdown, md, std::ios::out);
  if (!options.csv.empty()) {
    std::string csv =
        "scene,tier,variant,power,max_rel,p999_rel,median_rel,max_ulp,max_lsb8,off_by_one_code,non_finite,"
        "spread_samples,tolerance_failures,worst_ratio,best_pass_median_ms,min_ms,max_ms,ms_per_1M,samples_per_s,pass_medians_ms,"
        "status\n";
    for (const Row& r : rows) {
      const std::string head = fmt::format("{},{},{},{}", csv_field(r.scene), r.tier, r.variant, r.power);
      if (r.failure) {
        csv += head + ",,,,,,,,,,,,,,,," + csv_field("failed: " + *r.failure) + "\n";
        continue;
      }
      const ErrorMetrics& e = r.errors;
      std::string passes;
      for (double t : r.pass_medians_s) passes += fmt::format("{}{:.3f}", passes.empty() ? "" : " ", t * 1e3);
      csv += fmt::format("{},{:.6e},{:.6e},{:.6e},{:.6g},{:.6g},{},{},{},{},{:.6g},{:.6f},{:.6f},{:.6f},{:.6f},{:.6e},"
                         "{},{}\n",
                         head, e.max_rel, e.p999_rel, e.median_rel, e.max_ulp, e.max_lsb8, e.off_by_one_code,
                         e.non_finite, e.samples, r.comparison.failures, r.comparison.worst_ratio, r.median_s * 1e3,
                         r.min_s * 1e3, r.max_s * 1e3, r.ms_per_million, r.samples_per_s, passes,
                         r.comparison.passed() ? "ok" : "tolerance exceeded");
    }
    write(options.csv, csv, std::ios::out);
  }
  return status;
}

}  // namespace
}  // namespace phongc::bench

int main(int argc, char** argv) {
  phongc::bench::Options options;
  CLI::App app{"Accuracy against time of every precision tier and algorithm variant"};
  app.add_option("scenes", options.scene_files,
                 "Scene files (default: examples/studio.json, lantern_row.json, textured.json)")
      ->check(CLI::ExistingFile);
  app.add_option("--samples", options.samples, "Samples per timed dispatch")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 26))
      ->capture_default_str();
  app.add_option("--repetitions", options.repetitions, "Timed dispatches; the median is reported")
      ->check(CLI::Range(5, 1000))
      ->capture_default_str();
  app.add_option("--csv", options.csv, "Also write the rows as CSV to this file");
  app.add_option("--markdown", options.markdown, "Also write the report (as printed) to this file");
  app.add_option("--passes", options.passes,
                 "Time every row this many times, interleaved, and report the lowest median (shared machines)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  app.add_option("--device", options.device, "Use the first Vulkan device whose name contains this");
  CLI11_PARSE(app, argc, argv);
  return phongc::bench::run(options);
}
