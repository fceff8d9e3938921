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
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "analyse/plan.h"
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
  Scene values_scene;  // What fills the plan's block (the scene, or its run-time form).
  std::optional<std::string> failure;
  double worst_bound_ratio = 0;  // Of the 64 x 64 check.
  std::size_t checked_pixels = 0;
  RenderJob job;
  std::vector<double> seconds;
};

// The variants of `scene`, each with its frame job ready, or why not.
std::vector<Variant> variants_of(const Scene& scene, const Mesh& sphere, const Options& options) {
  std::vector<Variant> out;
  const auto add = [&](std::string name, Result<Plan> plan, const Scene& values_scene) {
    Variant v;
    v.name = std::move(name);
    v.values_scene = values_scene;
    if (!plan) {
      v.failure = "analyse: " + first_line(plan.errors());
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
  if (auto refusal = uber_refuses(scene, UberLimits{}))
    add("uber", *refusal, scene);
  else
    add("uber", uber_plan(UberLimits{}), scene);

  RenderSettings frame;
  frame.width = frame.height = options.size;
  for (Variant& v : out) {
    if (v.failure) continue;
    auto shaders = build_graphics_shaders(v.plan, BuildOptions{});
    if (!shaders) {
      v.failure = "build: " + first_line(shaders.errors());
      continue;
    }
    auto job = render_job(v.values_scene, v.plan, sphere, frame, *shaders, FragmentVariant::Plain);
    if (!job) {
      v.failure = "render_job: " + first_line(job.errors());
      continue;
    }
    v.job = std::move(*job);
  }
  return out;
}

// The 64 x 64 check of every pixel against its bound.
void verify(const Mesh& sphere, Renderer& renderer, Variant& v) {
  RenderSettings check;
  check.width = check.height = 64;
  auto r = render_and_verify(v.values_scene, v.plan, sphere, check, renderer, BuildOptions{});
  if (!r) {
    v.failure = "render: " + first_line(r.errors());
    return;
  }
  v.worst_bound_ratio = r->worst_bound_ratio;
  v.checked_pixels = r->pixels.size();
  if (!r->passed())
    v.failure = fmt::format("{} of {} pixels outside their bound (worst at {:.3g} of it)", r->outside_bound,
                            r->pixels.size(), r->worst_bound_ratio);
}

int run(const Options& options) {
  const auto started = std::chrono::steady_clock::now();
  const std::string load_at_start = load_average();
  auto renderer = Renderer::open(options.device);
  if (!renderer) {
    fmt::print(stderr, "bench_frames: no Vulkan device: {}\n", format(renderer.errors()));
    return 1;
  }
  const Mesh sphere = uv_sphere();
  std::string clock = "none (nothing timed)";
  bool any_failed = false;
  struct Line {
    std::string scene, lights;
    Variant variant;
    std::optional<double> vs_uber;
  };
  std::vector<Line> lines;
  for (const Scene& scene : ladder()) {
    fmt::print(stderr, "{} ({} directional, {} point)\n", scene.name, scene.directional_lights.size(),
               scene.point_lights.size());
    std::vector<Variant> variants = variants_of(scene, sphere, options);
    for (Variant& v : variants)
      if (!v.failure) verify(sphere, **renderer, v);
    for (int round = 0; round < options.rounds; ++round) {
      for (Variant& v : variants) {
        if (v.failure) continue;
        // Each call prepares a fresh frame, whose attachments' memory the
        // first draw touches first (page faults: ~50 ms a 1024x1024 frame on
        // lavapipe): one untimed draw each time, so a frame is a steady one.
        auto timing = (*renderer)->time_draws(v.job, /*warmup=*/1, /*repetitions=*/1);
        if (!timing) {
          v.failure = "timing: " + first_line(timing.errors());
          continue;
        }
        clock = timing->clock;
        v.seconds.push_back(timing->seconds.front());
      }
    }
    const Variant& uber = variants.back();
    for (Variant& v : variants) {
      Line line{scene.name,
                fmt::format("{}D + {}P", scene.directional_lights.size(), scene.point_lights.size()), v, {}};
      if (v.failure) {
        any_failed = true;
        fmt::print(stderr, "  {}: FAILED: {}\n", v.name, *v.failure);
      } else {
        fmt::print(stderr, "  {}: median {:.2f} ms; 64x64 check: {} pixels, worst at {:.3g} of bound\n", v.name,
                   median(v.seconds) * 1e3, v.checked_pixels, v.worst_bound_ratio);
        if (!uber.failure) line.vs_uber = median(uber.seconds) / median(v.seconds);
      }
      lines.push_back(std::move(line));
    }
  }
  const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  fmt::print("Device: {}; clock: {}; {}x{} frame of the default sphere; median of {} interleaved rounds\n",
             (*renderer)->device_name(), clock, options.size, options.size, options.rounds);
  fmt::print("Host: {} hardware threads; 1-minute load average {} at start, {} at end\n\n",
             std::thread::hardware_concurrency(), load_at_start, load_average());
  fmt::print("| scene | lights | variant | frame ms (median) | min | max | vs uber | 64x64 check: worst of bound |\n");
  fmt::print("|---|---|---|--:|--:|--:|--:|--:|\n");
  for (const Line& l : lines) {
    const Variant& v = l.variant;
    if (v.failure) {
      fmt::print("| {} | {} | {} | failed: {} | | | | |\n", l.scene, l.lights, v.name, *v.failure);
      continue;
    }
    fmt::print("| {} | {} | {} | {:.2f} | {:.2f} | {:.2f} | {} | {:.3g} |\n", l.scene, l.lights, v.name,
               median(v.seconds) * 1e3, *std::min_element(v.seconds.begin(), v.seconds.end()) * 1e3,
               *std::max_element(v.seconds.begin(), v.seconds.end()) * 1e3,
               l.vs_uber ? fmt::format("{:.2f}x", *l.vs_uber) : "n/a", v.worst_bound_ratio);
  }
  fmt::print("\nTotal run time: {:.1f} s\n", total_s);

  if (!options.csv.empty()) {
    std::ofstream csv(options.csv);
    csv << "scene,lights,variant,median_ms,min_ms,max_ms,vs_uber,worst_bound_ratio,status\n";
    for (const Line& l : lines) {
      const Variant& v = l.variant;
      if (v.failure) {
        csv << fmt::format("{},{},{},,,,,,{}\n", csv_field(l.scene), l.lights, v.name, csv_field("failed: " + *v.failure));
        continue;
      }
      csv << fmt::format("{},{},{},{:.4f},{:.4f},{:.4f},{},{:.4g},ok\n", csv_field(l.scene), l.lights, v.name,
                         median(v.seconds) * 1e3, *std::min_element(v.seconds.begin(), v.seconds.end()) * 1e3,
                         *std::max_element(v.seconds.begin(), v.seconds.end()) * 1e3,
                         l.vs_uber ? fmt::format("{:.4f}", *l.vs_uber) : std::string(), v.worst_bound_ratio);
    }
    if (!csv) {
      fmt::print(stderr, "bench_frames: could not write {}\n", options.csv);
      return 1;
    }
  }
  return any_failed ? 1 : 0;
}

}  // namespace
}  // namespace phongc::bench

int main(int argc, char** argv) {
  phongc::bench::Options options;
  CLI::App app{"Times a frame of each ladder scene through the graphics pipeline: baked, run-time values, uber"};
  app.add_option("--size", options.size, "Frame width and height in pixels")
      ->check(CLI::Range(16u, 4096u))
      ->capture_default_str();
  app.add_option("--rounds", options.rounds, "Timed frames of each variant, interleaved; the median is reported")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--device", options.device, "Use the first Vulkan device whose name contains this");
  app.add_option("--csv", options.csv, "Also write the table as CSV to this file");
  CLI11_PARSE(app, argc, argv);
  return phongc::bench::run(options);
}
