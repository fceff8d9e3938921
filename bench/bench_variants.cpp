// bench_variants: what specialisation buys. For a ladder of scenes from sparse
// to dense, builds three compute probes of the same lighting and times them on
// the Vulkan device:
//   baked    the scene's own plan, every value folded into the shader;
//   runtime  the same structure with every value read from the uniform block
//            (runtime.scene = true), light lists in the form the analysis
//            picks; then runtime-loop or runtime-unrolled, the other form;
//   uber     the general uber-shader (uber_plan(UberLimits{})), every value and
//            the light counts from the block, loops and branches at run time.
// Each probe is first checked against the double reference; a row whose
// shader disagrees is not timed.
//
// bench_variants [--samples N] [--warmup W] [--repetitions R] [--csv FILE] [--device NAME] [--glsl-dir DIR]
//                [--scene FILE]...
// With --scene, the scenes of those files replace the built-in ladder (their
// own run-time settings are ignored: baked means fully baked).
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>
#if defined(__SSE__) || defined(__x86_64__)
#include <xmmintrin.h>
#define PHONGC_BENCH_HAS_MXCSR 1
#endif

#include "bench_support.h"
#include "analyse/plan.h"
#include "compare/compare.h"
#include "compare/spread.h"
#include "compare/tolerance.h"
#include "load/load.h"
#include "pipeline/pipeline.h"
#include "reference/reference.h"
#include "run/run.h"
#include "scene/scene.h"
#include "values/values.h"

namespace phongc::bench {
namespace {

using bench::first_line;
using bench::instruction_count;
using bench::lit;
using bench::median;
using bench::timing_samples;

// ---------------------------------------------------------------------------
// Scenes: ladder() and its helpers in bench_support.h.



// ---------------------------------------------------------------------------




struct Row {
  std::string scene;
  std::size_t directional = 0;
  std::size_t point = 0;
  std::string variant;
  std::optional<std::string> failure;  // Set when the row was not timed.
  std::size_t instructions = 0;
  double median_s = 0;
  double min_s = 0;
  double max_s = 0;
  double samples_per_s = 0;
  std::optional<double> vs_uber;  // uber's median / this median: > 1 is faster than uber.
  double worst_ratio = 0;         // Of the verification: error / tolerance.
};

struct Options {
  std::size_t samples = 1u << 20;
  int warmup = 2;
  int repetitions = 7;
  std::string csv;
  std::string device;
  std::string glsl_dir;
  std::vector<std::string> scene_files;
  bool denormals_zero = false;
  bool verbose = false;
};

// Builds, verifies and times one variant.
Row measure(const Scene& scene, const std::string& variant, const Plan& plan, const Scene& values_scene,
            const std::vector<Sample>& bench_samples, ProbeRunner& runner, const Options& options,
            std::set<std::string>& clocks) {
  Row row;
  row.scene = scene.name;
  row.directional = scene.directional_lights.size();
  row.point = scene.point_lights.size();
  row.variant = variant;
  auto fail = [&](std::string why) {
    fmt::print(stderr, "  {} {}: FAILED: {}\n", scene.name, variant, why);
    row.failure = std::move(why);
    return row;
  };

  auto shader = build_shader(plan, ShaderStage::Compute, BuildOptions{});
  if (!shader) return fail("build: " + first_line(shader.errors()));
  row.instructions = instruction_count(shader->spirv);
  if (!options.glsl_dir.empty()) {
    std::ofstream(std::filesystem::path(options.glsl_dir) / fmt::format("{}.{}.comp", scene.name, variant))
        << shader->glsl;
  }

  std::vector<std::byte> values;
  if (!plan.block.empty()) {
    auto packed = pack_values(plan.block, values_scene);
    if (!packed) return fail("pack_values: " + first_line(packed.errors()));
    values = std::move(*packed);
  }

  // Check against the reference: the built-in spread (degenerate points
  // included) plus a strided subset of the samples that are timed.
  std::vector<Sample> check = sample_spread(scene);
  const std::size_t stride = std::max<std::size_t>(1, bench_samples.size() / 4096);
  for (std::size_t i = 0; i < bench_samples.size(); i += stride) check.push_back(bench_samples[i]);
  auto colors = runner.run(shader->spirv, check, values);
  if (!colors) return fail("run: " + first_line(colors.errors()));
  const auto expected = reference::shade_all<double>(rounded_to_float(scene), check);
  const Comparison comparison = compare(*colors, expected, fp32_tolerance(scene));
  row.worst_ratio = comparison.worst_ratio;
  if (!comparison.passed()) {
    return fail(fmt::format("disagrees with the reference on {} of {} samples (worst: sample {}, {:.3g}x its "
                            "tolerance, max abs error {:.3g})",
                            comparison.failures, comparison.samples, comparison.worst_sample,
                            comparison.worst_ratio, comparison.max_abs_error));
  }

  auto timing = runner.time_dispatches(shader->spirv, bench_samples, values, options.warmup, options.repetitions);
  if (!timing) return fail("timing: " + first_line(timing.errors()));
  clocks.insert(timing->clock);
  row.median_s = median(timing->seconds);
  row.min_s = *std::min_element(timing->seconds.begin(), timing->seconds.end());
  row.max_s = *std::max_element(timing->seconds.begin(), timing->seconds.end());
  row.samples_per_s = static_cast<double>(bench_samples.size()) / row.median_s;
  fmt::print(stderr, "  {} {}: {} instructions, median {:.3f} ms (min {:.3f}, max {:.3f}), check {:.2g}x tol\n",
             scene.name, variant, row.instructions, row.median_s * 1e3, row.min_s * 1e3, row.max_s * 1e3,
             row.worst_ratio);
  if (options.verbose) {
    std::string all;
    for (double t : timing->seconds) all += fmt::format(" {:.3f}", t * 1e3);
    fmt::print(stderr, "    every repetition, ms:{}\n", all);
  }
  return row;
}

std::string lights_of(const Row& r) { return fmt::format("{}D + {}P", r.directional, r.point); }

int run(const Options& options) {
  const auto started = std::chrono::steady_clock::now();
  const std::string load_at_start = load_average();
#ifdef PHONGC_BENCH_HAS_MXCSR
  const unsigned mxcsr = _mm_getcsr();
  // Threads inherit the floating-point environment of their creator (POSIX),
  // so the worker threads a CPU driver starts when the device opens flush
  // denormals too; this thread goes back to IEEE behaviour for the reference.
  if (options.denormals_zero) _mm_setcsr(mxcsr | 0x8040u);  // FTZ (bit 15) and DAZ (bit 6).
#else
  if (options.denormals_zero) {
    fmt::print(stderr, "bench_variants: --denormals-zero is only supported on x86\n");
    return 2;
  }
#endif
  auto runner = ProbeRunner::open(options.device);
#ifdef PHONGC_BENCH_HAS_MXCSR
  _mm_setcsr(mxcsr);
#endif
  if (!runner) {
    fmt::print(stderr, "bench_variants: no Vulkan device: {}\n", format(runner.errors()));
    return 1;
  }
  if (!options.glsl_dir.empty()) std::filesystem::create_directories(options.glsl_dir);
  fmt::print(stderr, "device: {}; generating {} samples\n", (*runner)->device_name(), options.samples);
  std::vector<Scene> scenes;
  if (options.scene_files.empty()) {
    scenes = ladder();
  } else {
    for (const auto& file : options.scene_files) {
      auto scene = load_scene_file(file);
      if (!scene) {
        fmt::print(stderr, "{}\n", format(scene.errors()));
        return 2;
      }
      if (!scene->runtime.values_given) {
        fmt::print(stderr, "bench_variants: {}: a light list gives only its count; the benchmark needs values\n",
                   file);
        return 2;
      }
      scene->runtime = RuntimeValues{};
      scenes.push_back(std::move(*scene));
    }
  }
  const std::vector<Sample> samples = timing_samples(options.samples);
  const UberLimits limits{};
  const Plan uber = uber_plan(limits);
  // The first dispatches after the device opens run up to 1.6x slower (buffers
  // first touched, thread pool and clocks ramping up): measured as a slow
  // first third of the first variant's repetitions. Half a second of untimed
  // uber dispatches before anything is measured removes that.
  if (auto probe = build_shader(uber, ShaderStage::Compute, BuildOptions{})) {
    if (auto values = pack_values(uber.block, scenes.front())) {
      const auto start = std::chrono::steady_clock::now();
      while (std::chrono::steady_clock::now() - start < std::chrono::milliseconds(500))
        if (!(*runner)->time_dispatches(probe->spirv, samples, *values, 0, 1)) break;
    }
  }

  std::vector<Row> rows;
  std::set<std::string> clocks;
  for (const Scene& scene : scenes) {
    fmt::print(stderr, "{} ({} directional, {} point)\n", scene.name, scene.directional_lights.size(),
               scene.point_lights.size());
    std::vector<Row> scene_rows;
    auto failed = [&](const std::string& variant, std::string why) {
      fmt::print(stderr, "  {} {}: FAILED: {}\n", scene.name, variant, why);
      Row r;
      r.scene = scene.name;
      r.directional = scene.directional_lights.size();
      r.point = scene.point_lights.size();
      r.variant = variant;
      r.failure = std::move(why);
      scene_rows.push_back(std::move(r));
    };

    if (auto plan = analyse(scene)) {
      scene_rows.push_back(measure(scene, "baked", *plan, scene, samples, **runner, options, clocks));
    } else {
      failed("baked", "analyse: " + first_line(plan.errors()));
    }

    // Run-time values in the form the analysis picks ("runtime"), then in the
    // other one, so loops and unrolling are measured side by side.
    Scene runtime_scene = scene;
    runtime_scene.runtime.scene = true;
    using Form = AnalysisOptions::ListForm;
    const bool loops = std::max(scene.directional_lights.size(), scene.point_lights.size()) > kLargestUnrolledList;
    for (auto [label, form] : {std::pair{"runtime", Form::Automatic},
                               std::pair{loops ? "runtime-unrolled" : "runtime-loop",
                                         loops ? Form::Unrolled : Form::Loop}}) {
      if (auto plan = analyse(runtime_scene, AnalysisOptions{.list_form = form})) {
        scene_rows.push_back(measure(scene, label, *plan, runtime_scene, samples, **runner, options, clocks));
      } else {
        failed(label, "analyse: " + first_line(plan.errors()));
      }
    }

    if (auto refusal = uber_refuses(scene, limits)) {
      failed("uber", "uber_refuses: " + format(*refusal));
    } else {
      scene_rows.push_back(measure(scene, "uber", uber, scene, samples, **runner, options, clocks));
    }

    const Row& uber_row = scene_rows.back();
    for (Row& r : scene_rows) {
      if (!r.failure && !uber_row.failure && uber_row.variant == "uber") r.vs_uber = uber_row.median_s / r.median_s;
    }
    rows.insert(rows.end(), scene_rows.begin(), scene_rows.end());
  }
  const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  std::string clock;
  for (const auto& c : clocks) clock += (clock.empty() ? "" : " / ") + c;
  if (clock.empty()) clock = "none (nothing timed)";
  fmt::print("Device: {}; clock: {}; N = {} samples; warm-up {} dispatches; median of {} timed dispatches{}\n",
             (*runner)->device_name(), clock, options.samples, options.warmup, options.repetitions,
             options.denormals_zero ? "; denormals flushed (FTZ/DAZ)" : "");
  fmt::print("Host: {} hardware threads; 1-minute load average {} at start, {} at end\n\n",
             std::thread::hardware_concurrency(), load_at_start, load_average());
  fmt::print("| scene | lights | variant | SPIR-V instructions | median ms | samples/s | vs uber |\n");
  fmt::print("|---|---|---|--:|--:|--:|--:|\n");
  bool any_failed = false;
  for (const Row& r : rows) {
    if (r.failure) {
      any_failed = true;
      fmt::print("| {} | {} | {} | {} | failed: {} | | |\n", r.scene, lights_of(r), r.variant,
                 r.instructions ? fmt::format("{}", r.instructions) : std::string(), r.failure->c_str());
      continue;
    }
    fmt::print("| {} | {} | {} | {} | {:.3f} | {:.3e} | {} |\n", r.scene, lights_of(r), r.variant, r.instructions,
               r.median_s * 1e3, r.samples_per_s, r.vs_uber ? fmt::format("{:.2f}x", *r.vs_uber) : "n/a");
  }
  fmt::print("\nSpeed-up over the uber-shader (uber median / variant median):\n");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (i > 0 && rows[i].scene == rows[i - 1].scene) continue;
    std::string line = fmt::format("  {}:", rows[i].scene);
    for (std::size_t j = i; j < rows.size() && rows[j].scene == rows[i].scene; ++j) {
      if (rows[j].variant == "uber") continue;
      line += fmt::format(" {}/uber = {}", rows[j].variant,
                          rows[j].vs_uber ? fmt::format("{:.2f}x", *rows[j].vs_uber) : "n/a");
    }
    fmt::print("{}\n", line);
  }
  fmt::print("\nTotal run time: {:.1f} s\n", total_s);

  if (!options.csv.empty()) {
    std::ofstream csv(options.csv);
    csv << "scene,directional,point,variant,spirv_instructions,median_ms,min_ms,max_ms,samples_per_s,vs_uber,"
           "status\n";
    for (const Row& r : rows) {
      if (r.failure) {
        csv << fmt::format("{},{},{},{},{},,,,,,{}\n", csv_field(r.scene), r.directional, r.point, r.variant,
                           r.instructions ? fmt::format("{}", r.instructions) : std::string(),
                           csv_field("failed: " + *r.failure));
        continue;
      }
      csv << fmt::format("{},{},{},{},{},{:.6f},{:.6f},{:.6f},{:.6e},{},ok\n", csv_field(r.scene), r.directional,
                         r.point, r.variant, r.instructions, r.median_s * 1e3, r.min_s * 1e3, r.max_s * 1e3,
                         r.samples_per_s, r.vs_uber ? fmt::format("{:.4f}", *r.vs_uber) : std::string());
    }
    if (!csv) {
      fmt::print(stderr, "bench_variants: could not write {}\n", options.csv);
      return 1;
    }
  }
  return any_failed ? 1 : 0;
}

}  // namespace
}  // namespace phongc::bench

int main(int argc, char** argv) {
  phongc::bench::Options options;
  CLI::App app{"Times baked, runtime-value and uber-shader probes over a ladder of scenes"};
  app.add_option("--samples", options.samples, "Samples per dispatch")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 26))
      ->capture_default_str();
  app.add_option("--warmup", options.warmup, "Untimed dispatches before the timed ones")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  app.add_option("--repetitions", options.repetitions, "Timed dispatches; the median is reported")
      ->check(CLI::Range(5, 1000))
      ->capture_default_str();
  app.add_option("--csv", options.csv, "Also write the table as CSV to this file");
  app.add_option("--device", options.device, "Use the first Vulkan device whose name contains this");
  app.add_option("--glsl-dir", options.glsl_dir, "Write each variant's generated GLSL probe into this folder");
  app.add_option("--scene", options.scene_files, "Benchmark the scene of this JSON file instead of the built-in ladder "
                 "(repeatable)")
      ->check(CLI::ExistingFile);
  app.add_flag("--denormals-zero", options.denormals_zero,
               "Diagnostic: set FTZ/DAZ before opening the device, so a CPU driver's threads (lavapipe) flush "
               "denormals");
  app.add_flag("-v,--verbose", options.verbose, "Print every timed repetition to stderr");
  CLI11_PARSE(app, argc, argv);
  return phongc::bench::run(options);
}
