// bench_frames: what specialisation buys in the shader users ship. For the
// ladder of scenes (bench_support.h), times a frame of the default sphere drawn with
// the scene's own vertex and fragment shaders through the graphics pipeline
// (run/render.h), baked vs run-time values vs the uber-shader, as
// bench_variants does for the probe.
//
// Each variant is first rendered at 64 x 64 with the capture variant of its
// fragment shader and every covered pixel checked against the oracle within
// its bound (pipeline/render_check.h): the verdict is printed next to its
// time, and a variant that fails is not timed. The timed frames use the
// plain fragment shader (FragColor only), the bytes `phongc build` writes.
//
// Variants are interleaved: each round times one frame of every variant of
// the scene in turn (each after an untimed one), so drift in the machine's
// speed touches them alike; the median of the rounds is reported.
//
// bench_frames [--size N] [--rounds R] [--device NAME] [--csv FILE]
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "analyse/plan.h"
#include "bench_report.h"
#include "bench_support.h"
#include "mesh/mesh.h"
#include "pipeline/pipeline.h"
#include "pipeline/render_check.h"
#include "run/render.h"

namespace phongc::bench {
namespace {

struct Options {
  std::uint32_t size = 1024;
  int rounds = 7;
  std::string device;
  std::string csv;
};

struct Variant {
  std::string name;
  Plan plan;
  Scene values_scene;              // What fills the plan's block (the scene, or its run-time form).
  std::optional<Verdict> verdict;  // Of the 64 x 64 check, when it ran.
  RenderJob job;
  Timed frames;  // Its failure: why it was not (or no longer) timed.
};

// The variants of `scene`, each with its frame job ready, or why not.
std::vector<Variant> variants_of(const Scene& scene, const Mesh& sphere, const Options& options) {
  std::vector<Variant> out;
  const auto add = [&](std::string name, Result<Plan> plan, const Scene& values_scene) {
    Variant v;
    v.name = std::move(name);
    v.values_scene = values_scene;
    if (!plan) {
      v.frames.failure = "analyse: " + first_line(plan.errors());
      out.push_back(std::move(v));
      return;
    }
    v.plan = std::move(*plan);
    out.push_back(std::move(v));
  };
  add("baked", analyse(scene), scene);
  Scene runtime = scene;
  runtime.runtime.scene = true;
  add("runtime", analyse(runtime), runtime);
  if (auto refusal = uber_refuses(scene, UberLimits{})) add("uber", *refusal, scene);
  else add("uber", uber_plan(UberLimits{}), scene);

  RenderSettings frame;
  frame.width = frame.height = options.size;
  for (Variant& v : out) {
    if (v.frames.failure) continue;
    auto shaders = build_graphics_shaders(v.plan, BuildOptions{});
    if (!shaders) {
      v.frames.failure = "build: " + first_line(shaders.errors());
      continue;
    }
    auto job = render_job(v.values_scene, v.plan, sphere, frame, *shaders, FragmentVariant::Plain);
    if (!job) {
      v.frames.failure = "render_job: " + first_line(job.errors());
      continue;
    }
    v.job = std::move(*job);
  }
  return out;
}

// The 64 x 64 check of every pixel against its bound.
void check_pixels(const Mesh& sphere, Renderer& renderer, Variant& v) {
  RenderSettings check;
  check.width = check.height = 64;
  auto r = render_and_verify(v.values_scene, v.plan, sphere, check, renderer, BuildOptions{});
  if (!r) {
    v.frames.failure = "render: " + first_line(r.errors());
    return;
  }
  v.verdict = verdict_of(*r);
  if (!v.verdict->passed) v.frames.failure = "check: " + describe(*v.verdict);
}

struct Line {
  std::string scene, lights;
  Variant variant;
  std::optional<double> vs_uber;
};

Table table_of(const std::vector<Line>& lines) {
  std::vector<Column> columns = {{"scene", "scene"},
                                 {"lights", "lights"},
                                 {"variant", "variant"},
                                 {"frame ms (median)", "median_ms", Align::Right},
                                 {"min", "min_ms", Align::Right},
                                 {"max", "max_ms", Align::Right},
                                 {"vs uber", "vs_uber", Align::Right}};
  for (Column& c : verdict_columns()) columns.push_back(std::move(c));
  columns.back().heading = "64x64 check: worst of bound";
  columns.push_back({"", "status"});
  Table table(std::move(columns));
  for (const Line& l : lines) {
    const Variant& v = l.variant;
    std::vector<Cell> cells = {l.scene, l.lights, v.name};
    if (v.frames.failure) {
      add_failure_cells(cells, *v.frames.failure, 4);
    } else {
      add_spread_cells(cells, v.frames.spread(), 1e3, 2, 4);
      cells.push_back(ratio_cell(l.vs_uber));
    }
    add_verdict_cells(cells, v.verdict);
    cells.push_back(status_cell(v.frames.failure));
    table.add(std::move(cells));
  }
  return table;
}

int run(const Options& options) {
  const RunRecord record;
  auto renderer = Renderer::open(options.device);
  if (!renderer) {
    fmt::print(stderr, "bench_frames: no Vulkan device: {}\n", format(renderer.errors()));
    return 1;
  }
  const Mesh sphere = uv_sphere();
  Clocks clocks;
  bool any_failed = false;
  std::vector<Line> lines;
  for (const Scene& scene : ladder()) {
    fmt::print(stderr, "{} ({} directional, {} point)\n", scene.name, scene.directional_lights.size(),
               scene.point_lights.size());
    std::vector<Variant> variants = variants_of(scene, sphere, options);
    std::vector<Timed*> timed;
    for (Variant& v : variants) {
      if (!v.frames.failure) check_pixels(sphere, **renderer, v);
      timed.push_back(&v.frames);
    }
    time_interleaved(timed, options.rounds, [&](std::size_t i, int) -> Measurement {
      // Each call prepares a fresh frame, whose attachments' memory the
      // first draw touches first (page faults: ~50 ms a 1024x1024 frame on
      // lavapipe): one untimed draw each time, so a frame is a steady one.
      auto timing = (*renderer)->time_draws(variants[i].job, /*warmup=*/1, /*repetitions=*/1);
      if (!timing) return "timing: " + first_line(timing.errors());
      clocks.add(timing->clock);
      return timing->seconds.front();
    });
    const Variant& uber = variants.back();
    for (Variant& v : variants) {
      Line line{
          scene.name, fmt::format("{}D + {}P", scene.directional_lights.size(), scene.point_lights.size()), v, {}};
      if (v.frames.failure) {
        any_failed = true;
        fmt::print(stderr, "  {}: FAILED: {}\n", v.name, *v.frames.failure);
      } else {
        fmt::print(stderr, "  {}: median {:.2f} ms; 64x64 check: {}\n", v.name, v.frames.spread().median * 1e3,
                   describe(*v.verdict));
        if (!uber.frames.failure) line.vs_uber = uber.frames.spread().median / v.frames.spread().median;
      }
      lines.push_back(std::move(line));
    }
  }

  fmt::print("Device: {}; clock: {}; {}x{} frame of the default sphere; median of {} interleaved rounds\n",
             (*renderer)->device_name(), clocks.text(), options.size, options.size, options.rounds);
  fmt::print("{}\n\n", record.host());
  const Table table = table_of(lines);
  fmt::print("{}", table.markdown());
  fmt::print("\n{}\n", record.total());
  if (!options.csv.empty() && !write_file(options.csv, table.csv(), "bench_frames")) return 1;
  return any_failed ? 1 : 0;
}

void add_options(CLI::App& app, Options& options) {
  add_bounded(app, "--size", options.size, 16u, 4096u, "Frame width and height in pixels");
  add_bounded(app, "--rounds", options.rounds, 1, 1000,
              "Timed frames of each variant, interleaved; the median is reported");
  add_device_option(app, options.device);
  add_csv_option(app, options.csv);
}

}  // namespace
}  // namespace phongc::bench

int main(int argc, char** argv) {
  return phongc::bench::bench_main(
      argc, argv, "Times a frame of each ladder scene through the graphics pipeline: baked, run-time values, uber",
      phongc::bench::add_options, phongc::bench::run);
}
