// bench_variants: what specialisation buys. For a ladder of scenes from sparse
// to dense, builds three compute probes of the same lighting and times them on
// the Vulkan device:
//   baked    the scene's own plan, every value folded into the shader;
//   runtime  the same structure with every value read from the uniform block
//            (runtime.scene = true), light lists in the form the analysis
//            picks; then runtime-loop or runtime-unrolled, the other form;
//   uber     the general uber-shader (uber_plan(UberLimits{})), every value and
//            the light counts from the block, loops and branches at run time.
// Each probe goes through verify() (pipeline/pipeline.h) first, on the
// built-in spread and a strided subset of the timed samples: judged against
// the 113-bit oracle within the stated tolerance and the propagated bound,
// as `phongc check` judges it. The verdict is printed next to the time; a
// row that fails is not timed. What is timed is the probe verify built and
// the values it packed, on a device with the driver's disk cache as the
// environment sets it; beside it, phongc's build of that probe and the
// driver's compile of its pipeline when verify() ran it, on a device opened
// with that cache off (bench_report.h ProbeRunners; run/timing.h
// PipelineCreation: the uber-shader is one module for every scene, so only
// its first row's is cold).
//
// bench_variants [--samples N] [--warmup W] [--repetitions R] [--csv FILE] [--device NAME] [--glsl-dir DIR]
//                [--scene FILE]...
// With --scene, the scenes of those files replace the built-in ladder (their
// own run-time settings are ignored: baked means fully baked).
#include <fmt/format.h>
#include <CLI/CLI.hpp>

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
#include <string>
#include <vector>
#if defined(__SSE__) || defined(__x86_64__)
#include <xmmintrin.h>
#define PHONGC_BENCH_HAS_MXCSR 1
#endif

#include "analyse/plan.h"
#include "bench_report.h"
#include "bench_support.h"
#include "compare/spread.h"
#include "load/load.h"
#include "pipeline/pipeline.h"
#include "run/run.h"
#include "scene/scene.h"
#include "values/values.h"

namespace phongc::bench {
namespace {

// The timed samples checked too, at most, on top of the built-in spread
// (the degenerate points, about 3,100): a stride through them covers the rest
// of the sphere. verify() evaluates the 113-bit oracle at each: with 4,096
// here, dense_40's 7,202 samples took 7 to 11 s a variant on a loaded 2-core
// host, the whole ladder's checks a minute; its time per variant is printed
// to stderr.
constexpr std::size_t kCheckedTimedSamples = 1024;

struct Row {
  std::string scene;
  std::size_t directional = 0;
  std::size_t point = 0;
  std::string variant;
  std::optional<std::string> failure;  // Set when the row was not timed.
  std::optional<Verdict> verdict;      // Of verify(), when it ran.
  std::size_t instructions = 0;
  double build_s = 0;                        // phongc's build of the probe.
  std::optional<PipelineCreation> creation;  // When verify() ran it.
  Spread seconds;
  double samples_per_s = 0;
  std::optional<double> vs_uber;  // uber's median / this median: > 1 is faster than uber.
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

Row row_of(const Scene& scene, const std::string& variant) {
  Row row;
  row.scene = scene.name;
  row.directional = scene.directional_lights.size();
  row.point = scene.point_lights.size();
  row.variant = variant;
  return row;
}

// Verifies and times one variant. `values_scene` is what verify() is given:
// the scene, or its run-time form, whose values fill the block.
Row measure(const Scene& scene, const std::string& variant, const Plan& plan, const Scene& values_scene,
            const std::vector<Sample>& bench_samples, ProbeRunners& runners, const Options& options, Clocks& clocks) {
  Row row = row_of(scene, variant);
  auto fail = [&](std::string why) {
    fmt::print(stderr, "  {} {}: FAILED: {}\n", scene.name, variant, why);
    row.failure = std::move(why);
    return row;
  };

  std::vector<Sample> check = sample_spread(scene);
  const std::size_t stride = std::max<std::size_t>(1, bench_samples.size() / kCheckedTimedSamples);
  for (std::size_t i = 0; i < bench_samples.size(); i += stride) check.push_back(bench_samples[i]);
  auto [built, build_s] = time_of([&] { return build_shader(plan, ShaderStage::Compute, BuildOptions{}); });
  if (!built) return fail("build: " + first_line(built.errors()));
  row.build_s = build_s;
  auto [verification, check_s] =
      time_of([&] { return verify_probe(values_scene, plan, std::move(*built), check, *runners.compile); });
  if (!verification) return fail("verify: " + first_line(verification.errors()));
  row.creation = verification->pipeline_creation;
  const BuiltShader& probe = verification->probe;
  row.instructions = instruction_count(probe.spirv);
  if (!options.glsl_dir.empty()) {
    std::ofstream(std::filesystem::path(options.glsl_dir) / fmt::format("{}.{}.comp", scene.name, variant))
        << probe.glsl;
  }
  row.verdict = verdict_of(*verification);
  if (!row.verdict->passed) return fail("check: " + describe(*row.verdict));

  auto timing = runners.timed->time_dispatches(probe.spirv, bench_samples, verification->values, options.warmup,
                                               options.repetitions, verification->color_format);
  if (!timing) return fail("timing: " + first_line(timing.errors()));
  clocks.add(timing->clock);
  row.seconds = spread_of(timing->seconds);
  row.samples_per_s = static_cast<double>(bench_samples.size()) / row.seconds.median;
  fmt::print(
      stderr,
      "  {} {}: {} instructions, built in {:.1f} ms, driver compile {:.1f} ms, median {:.3f} ms (min {:.3f}, max "
      "{:.3f}); check ({:.2f} s): {}\n",
      scene.name, variant, row.instructions, build_s * 1e3, row.creation ? row.creation->total_seconds() * 1e3 : 0,
      row.seconds.median * 1e3, row.seconds.min * 1e3, row.seconds.max * 1e3, check_s, describe(*row.verdict));
  if (options.verbose) {
    std::string all;
    for (double t : timing->seconds) all += fmt::format(" {:.3f}", t * 1e3);
    fmt::print(stderr, "    every repetition, ms:{}\n", all);
  }
  return row;
}

Table table_of(const std::vector<Row>& rows, const DriverShaderCache& cache) {
  std::vector<Column> columns = {{"scene", "scene"},
                                 {"lights", ""},
                                 {"", "directional"},
                                 {"", "point"},
                                 {"variant", "variant"},
                                 {"SPIR-V instructions", "spirv_instructions", Align::Right},
                                 {"build ms", "build_ms", Align::Right}};
  for (Column& c : compile_columns()) columns.push_back(std::move(c));
  for (Column c : std::vector<Column>{{"median ms", "median_ms", Align::Right},
                                      {"min", "min_ms", Align::Right},
                                      {"max", "max_ms", Align::Right},
                                      {"samples/s", "samples_per_s", Align::Right},
                                      {"vs uber", "vs_uber", Align::Right}})
    columns.push_back(std::move(c));
  for (Column& c : verdict_columns()) columns.push_back(std::move(c));
  columns.push_back({"", "status"});
  Table table(std::move(columns));
  for (const Row& r : rows) {
    std::vector<Cell> cells = {r.scene,
                               Cell(fmt::format("{}D + {}P", r.directional, r.point), ""),
                               std::to_string(r.directional),
                               std::to_string(r.point),
                               r.variant,
                               r.instructions ? std::to_string(r.instructions) : ""};
    if (r.instructions) cells.push_back(ms_cell(r.build_s));
    else cells.emplace_back();
    add_compile_cells(cells, r.creation, cache);
    if (r.failure) {
      add_failure_cells(cells, *r.failure, 5);
    } else {
      add_spread_cells(cells, r.seconds, 1e3, 3, 6);
      cells.push_back({fmt::format("{:.3e}", r.samples_per_s), fmt::format("{:.6e}", r.samples_per_s)});
      cells.push_back(ratio_cell(r.vs_uber));
    }
    add_verdict_cells(cells, r.verdict);
    cells.push_back(status_cell(r.failure));
    table.add(std::move(cells));
  }
  return table;
}

int run(const Options& options) {
  const RunRecord record;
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
  auto runners = open_probe_runners(options.device);
#ifdef PHONGC_BENCH_HAS_MXCSR
  _mm_setcsr(mxcsr);
#endif
  if (!runners) {
    fmt::print(stderr, "bench_variants: no Vulkan device: {}\n", format(runners.errors()));
    return 1;
  }
  if (!options.glsl_dir.empty()) std::filesystem::create_directories(options.glsl_dir);
  fmt::print(stderr, "device: {}; generating {} samples\n", runners->timed->device_name(), options.samples);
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
        fmt::print(stderr, "bench_variants: {}: a light list gives only its count; the benchmark needs values\n", file);
        return 2;
      }
      scene->runtime = RuntimeValues{};
      scenes.push_back(std::move(*scene));
    }
  }
  const std::vector<Sample> samples = timing_samples(options.samples);
  const UberLimits limits{};
  const Plan uber = uber_plan(limits);
  // Before anything is measured: the process's first build and pipeline
  // (warm_up_probe), then half a second of untimed dispatches, of a probe no
  // row has.
  if (auto warmed = warm_up_probe(AnalysisOptions{}, {runners->compile.get()}))
    warm_up(std::chrono::milliseconds(500),
            [&] { return bool(runners->timed->time_dispatches(warmed->probe.spirv, samples, {}, 0, 1)); });

  std::vector<Row> rows;
  Clocks clocks;
  for (const Scene& scene : scenes) {
    fmt::print(stderr, "{} ({} directional, {} point)\n", scene.name, scene.directional_lights.size(),
               scene.point_lights.size());
    std::vector<Row> scene_rows;
    auto failed = [&](const std::string& variant, std::string why) {
      fmt::print(stderr, "  {} {}: FAILED: {}\n", scene.name, variant, why);
      scene_rows.push_back(row_of(scene, variant));
      scene_rows.back().failure = std::move(why);
    };

    if (auto plan = analyse(scene)) {
      scene_rows.push_back(measure(scene, "baked", *plan, scene, samples, *runners, options, clocks));
    } else {
      failed("baked", "analyse: " + first_line(plan.errors()));
    }

    // Run-time values in the form the analysis picks ("runtime"), then in the
    // other one, so loops and unrolling are measured side by side.
    Scene runtime_scene = scene;
    runtime_scene.runtime.scene = true;
    using Form = AnalysisOptions::ListForm;
    const bool loops = std::max(scene.directional_lights.size(), scene.point_lights.size()) > kLargestUnrolledList;
    for (auto [label, form] :
         {std::pair{"runtime", Form::Automatic},
          std::pair{loops ? "runtime-unrolled" : "runtime-loop", loops ? Form::Unrolled : Form::Loop}}) {
      if (auto plan = analyse(runtime_scene, AnalysisOptions{.list_form = form})) {
        scene_rows.push_back(measure(scene, label, *plan, runtime_scene, samples, *runners, options, clocks));
      } else {
        failed(label, "analyse: " + first_line(plan.errors()));
      }
    }

    if (auto refusal = uber_refuses(scene, limits)) {
      failed("uber", "uber_refuses: " + format(*refusal));
    } else {
      scene_rows.push_back(measure(scene, "uber", uber, scene, samples, *runners, options, clocks));
    }

    const Row& uber_row = scene_rows.back();
    for (Row& r : scene_rows) {
      if (!r.failure && !uber_row.failure && uber_row.variant == "uber")
        r.vs_uber = uber_row.seconds.median / r.seconds.median;
    }
    rows.insert(rows.end(), scene_rows.begin(), scene_rows.end());
  }

  fmt::print("Device: {}; clock: {}; N = {} samples; warm-up {} dispatches; median of {} timed dispatches{}\n",
             runners->timed->device_name(), clocks.text(), options.samples, options.warmup, options.repetitions,
             options.denormals_zero ? "; denormals flushed (FTZ/DAZ)" : "");
  fmt::print(
      "Check: verify() on the built-in spread and {} of the timed samples, against the 113-bit oracle within "
      "the stated tolerance and the propagated bound (worst of bound: the largest error / bound)\n",
      std::min(options.samples, kCheckedTimedSamples));
  fmt::print("{}\n", record.host());
  fmt::print(
      "{}; build ms = phongc's build of the probe (emit, compile, optimise, validate), wall clock, after an "
      "untimed build and pipeline of a scene no row has (what a process does once: glslang's tables, the "
      "driver's start)\n\n",
      driver_cache_line(*runners));
  const Table table = table_of(rows, runners->compile->driver_shader_cache());
  fmt::print("{}", table.markdown());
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
  fmt::print("\n{}\n", record.total());

  bool any_failed = std::any_of(rows.begin(), rows.end(), [](const Row& r) { return r.failure.has_value(); });
  if (!options.csv.empty() && !write_file(options.csv, table.csv(), "bench_variants")) any_failed = true;
  return any_failed ? 1 : 0;
}

void add_options(CLI::App& app, Options& options) {
  add_bounded(app, "--samples", options.samples, std::size_t{1}, std::size_t{1} << 26, "Samples per dispatch");
  add_bounded(app, "--warmup", options.warmup, 0, 1000, "Untimed dispatches before the timed ones");
  add_bounded(app, "--repetitions", options.repetitions, 5, 1000, "Timed dispatches; the median is reported");
  add_csv_option(app, options.csv);
  add_device_option(app, options.device);
  app.add_option("--glsl-dir", options.glsl_dir, "Write each variant's generated GLSL probe into this folder");
  app.add_option("--scene", options.scene_files,
                 "Benchmark the scene of this JSON file instead of the built-in ladder "
                 "(repeatable)")
      ->check(CLI::ExistingFile);
  app.add_flag("--denormals-zero", options.denormals_zero,
               "Diagnostic: set FTZ/DAZ before opening the device, so a CPU driver's threads (lavapipe) flush "
               "denormals");
  app.add_flag("-v,--verbose", options.verbose, "Print every timed repetition to stderr");
}

}  // namespace
}  // namespace phongc::bench

int main(int argc, char** argv) {
  return phongc::bench::bench_main(argc, argv,
                                   "Times baked, runtime-value and uber-shader probes over a ladder of scenes",
                                   phongc::bench::add_options, phongc::bench::run);
}
