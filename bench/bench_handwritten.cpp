// bench_handwritten: what phongc's robustness costs against the shader one
// writes by hand. bench/handwritten/phong.comp lights the scene of
// bench/handwritten/studio_4.json (1 directional + 4 point lights, shininess
// 32) with the builtin normalize, reflect and pow and lit / dot(d, d): fast,
// and wrong on the hard cases (a zero normal, a light on the point, extreme
// lengths). phongc's probe of the same scene is built by build_shader; the
// hand-written GLSL goes through the same compile and optimise path. Both are
// checked against the 113-bit oracle (phongc's on the built-in spread, hard
// samples included, and the timed samples; the hand-written one on the timed
// samples, its failures on the spread counted and printed), then timed through
// one runner, interleaved (bench_report.h time_interleaved): each round
// times each shader once after one untimed dispatch; the median of the rounds
// is reported, in fp32 and fp64.
//
// bench_handwritten [--samples N] [--rounds R] [--device NAME] [--power pow|squaring] [--glsl-dir DIR]
//                   [--csv FILE] [--handwritten FILE] [--tier fp32|fp64]...
// Exit status 1 when a shader fails its check (or a step fails), 0 otherwise;
// the speed is printed, not judged (the machine may be loaded).
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "analyse/plan.h"
#include "bench_report.h"
#include "bench_support.h"
#include "compare/compare.h"
#include "compare/spread.h"
#include "compile/compile.h"
#include "load/load.h"
#include "optimise/optimise.h"
#include "pipeline/pipeline.h"
#include "run/run.h"

namespace phongc::bench {
namespace {

const std::filesystem::path kHandwrittenDir = std::filesystem::path(PHONGC_SOURCE_DIR) / "bench" / "handwritten";

struct Options {
  std::size_t samples = 1u << 20;
  int rounds = 15;
  std::string device;
  std::string power = "pow";  // fp32's x^32 in the hand-written shader; fp64 always squares.
  std::string glsl_dir;
  std::string csv;
  std::vector<std::string> tiers{"fp32", "fp64"};
  // The hand-written shader's GLSL; another file lets a variant of it (or of
  // phongc's own probe, written out by --glsl-dir) be timed against phongc's.
  std::string handwritten = (kHandwrittenDir / "phong.comp").string();
};

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The hand-written GLSL with the variant's defines after its #version line.
std::string handwritten_glsl(Precision precision, const Options& options) {
  std::string glsl = read_text(options.handwritten);
  std::string defines;
  if (precision == Precision::Fp64) defines += "#define PHONG_FP64\n";
  if (options.power == "squaring") defines += "#define PHONG_POWER_BY_SQUARING\n";
  const std::size_t after_version = glsl.find('\n') + 1;
  return glsl.insert(after_version, defines);
}

// The entries [from, to) of `v`.
template <typename T>
std::vector<T> slice(const std::vector<T>& v, std::size_t from, std::size_t to) {
  return {v.begin() + static_cast<std::ptrdiff_t>(from), v.begin() + static_cast<std::ptrdiff_t>(to)};
}

struct TierResult {
  Precision precision = Precision::Fp32;
  std::size_t phongc_instructions = 0;
  std::size_t handwritten_instructions = 0;
  Timed phongc, handwritten;
  Verdict phongc_verdict;
  std::size_t handwritten_hard_failures = 0;  // Of the built-in spread's samples.
  std::size_t hard_samples = 0;
};

// Builds and checks both shaders of `precision`, then times them interleaved.
// Returns false (after printing why) when a step or a check fails.
bool measure(const Scene& scene, Precision precision, ProbeRunner& runner, const std::vector<Sample>& timed,
             const Options& options, Clocks& clocks, TierResult& result) {
  result.precision = precision;
  const std::string tier(name(precision));
  auto fail = [&](const std::string& what) {
    fmt::print(stderr, "bench_handwritten {}: {}\n", tier, what);
    return false;
  };
  AnalysisOptions analysis;
  analysis.precision = precision;
  auto plan = analyse(scene, analysis);
  if (!plan) return fail("analyse: " + first_line(plan.errors()));

  // Checked: a strided subset of the timed samples (ordinary inputs) first,
  // then the built-in spread (hard cases included).
  std::vector<Sample> check;
  const std::size_t stride = std::max<std::size_t>(1, timed.size() / 4096);
  for (std::size_t i = 0; i < timed.size(); i += stride) check.push_back(timed[i]);
  const std::size_t ordinary = check.size();
  const std::vector<Sample> spread = sample_spread(scene);
  check.insert(check.end(), spread.begin(), spread.end());

  auto verification = verify(scene, *plan, check, runner, BuildOptions{});
  if (!verification) return fail("phongc probe: " + first_line(verification.errors()));
  result.phongc_verdict = verdict_of(*verification);
  if (!verification->passed()) return fail("phongc's probe fails its check: " + describe(result.phongc_verdict));

  const std::string glsl = handwritten_glsl(precision, options);
  auto compiled = compile_glsl(glsl, ShaderStage::Compute);
  if (!compiled) return fail("compile the hand-written shader: " + first_line(compiled.errors()));
  auto handwritten = optimise_and_validate(*compiled, OptimisationLevel::Performance);
  if (!handwritten) return fail("optimise the hand-written shader: " + first_line(handwritten.errors()));
  if (!options.glsl_dir.empty()) {
    std::filesystem::create_directories(options.glsl_dir);
    std::ofstream(std::filesystem::path(options.glsl_dir) / fmt::format("phongc.{}.comp", tier))
        << verification->probe.glsl;
    std::ofstream(std::filesystem::path(options.glsl_dir) / fmt::format("handwritten.{}.comp", tier)) << glsl;
  }

  auto colors = runner.run(*handwritten, check, {}, verification->color_format);
  if (!colors) return fail("run the hand-written shader: " + first_line(colors.errors()));
  const auto& reference = verification->reference;
  const Comparison on_ordinary =
      compare(slice(*colors, 0, ordinary), slice(reference, 0, ordinary), verification->tolerance);
  if (!on_ordinary.passed())
    return fail(
        fmt::format("the hand-written shader disagrees with the oracle on {} of {} ordinary samples "
                    "(worst {:.3g}x the tolerance): it does not light the same scene",
                    on_ordinary.failures, ordinary, on_ordinary.worst_ratio));
  const Comparison on_hard = compare(slice(*colors, ordinary, check.size()), slice(reference, ordinary, check.size()),
                                     verification->tolerance);
  result.handwritten_hard_failures = on_hard.failures;
  result.hard_samples = spread.size();

  const std::vector<const std::vector<std::uint32_t>*> modules{&verification->probe.spirv, &*handwritten};
  result.phongc_instructions = instruction_count(*modules[0]);
  result.handwritten_instructions = instruction_count(*modules[1]);
  // Each round times each shader once, after one untimed dispatch of it.
  time_interleaved({&result.phongc, &result.handwritten}, options.rounds, [&](std::size_t entry, int) -> Measurement {
    auto timing = runner.time_dispatches(*modules[entry], timed, verification->values,
                                         /*warmup=*/1, /*repetitions=*/1, verification->color_format);
    if (!timing) return first_line(timing.errors());
    clocks.add(timing->clock);
    return timing->seconds.front();
  });
  for (const Timed* t : {&result.phongc, &result.handwritten})
    if (t->failure) return fail("timing: " + *t->failure);
  fmt::print(stderr, "  {}: phongc {:.3f} ms, hand-written {:.3f} ms (medians of {} rounds)\n", tier,
             result.phongc.spread().median * 1e3, result.handwritten.spread().median * 1e3, options.rounds);
  return true;
}

int run(const Options& options) {
  const RunRecord record;
  auto scene = load_scene_file(kHandwrittenDir / "studio_4.json");
  if (!scene) {
    fmt::print(stderr, "{}\n", format(scene.errors()));
    return 1;
  }
  auto runner = ProbeRunner::open(options.device);
  if (!runner) {
    fmt::print(stderr, "bench_handwritten: no Vulkan device: {}\n", format(runner.errors()));
    return 1;
  }
  const std::vector<Sample> timed = timing_samples(options.samples);
  Clocks clocks;
  std::vector<TierResult> results;
  for (const std::string& tier : options.tiers) {
    const Precision precision = tier == "fp64" ? Precision::Fp64 : Precision::Fp32;
    TierResult result;
    if (!measure(*scene, precision, **runner, timed, options, clocks, result)) return 1;
    results.push_back(std::move(result));
  }
  std::vector<Column> columns{{"tier", "tier"},
                              {"phongc ms", "phongc_median_ms", Align::Right},
                              {"hand-written ms", "handwritten_median_ms", Align::Right},
                              {"phongc speed / hand-written", "speed_ratio", Align::Right},
                              {"SPIR-V instructions (phongc, hand-written)", "", Align::Right},
                              {"hand-written wrong on the spread", "handwritten_spread_failures", Align::Right}};
  for (auto& c : verdict_columns()) columns.push_back(c);
  Table table(columns);
  for (const TierResult& r : results) {
    const double phongc_ms = r.phongc.spread().median * 1e3, handwritten_ms = r.handwritten.spread().median * 1e3;
    std::vector<Cell> row{
        std::string(name(r.precision)),
        {fmt::format("{:.3f}", phongc_ms), fmt::format("{:.6g}", phongc_ms)},
        {fmt::format("{:.3f}", handwritten_ms), fmt::format("{:.6g}", handwritten_ms)},
        {fmt::format("{:.3f}x", handwritten_ms / phongc_ms), fmt::format("{:.6g}", handwritten_ms / phongc_ms)},
        {fmt::format("{}, {}", r.phongc_instructions, r.handwritten_instructions), ""},
        {fmt::format("{} of {}", r.handwritten_hard_failures, r.hard_samples),
         std::to_string(r.handwritten_hard_failures)}};
    for (auto& c : verdict_cells(r.phongc_verdict)) row.push_back(c);
    table.add(row);
  }
  fmt::print(
      "Device: {}; clock: {}; scene {} (1 directional + 4 point lights, shininess 32); N = {} samples; "
      "median of {} interleaved rounds, each dispatch after an untimed one; hand-written fp32 power: {}\n",
      (*runner)->device_name(), clocks.text(), scene->name, options.samples, options.rounds,
      options.power == "pow" ? "pow(x, 32.0)" : "five squarings");
  fmt::print("{}\n\n{}{}\n", record.host(), table.markdown(), record.total());
  if (!options.csv.empty() && !write_file(options.csv, table.csv(), "bench_handwritten")) return 1;
  return 0;
}

}  // namespace
}  // namespace phongc::bench

int main(int argc, char** argv) {
  phongc::bench::Options options;
  CLI::App app{"Times phongc's probe against a hand-written GLSL shader of the same scene, fp32 and fp64"};
  phongc::bench::add_bounded(app, "--samples", options.samples, std::size_t{1}, std::size_t{1} << 26,
                             "Samples per dispatch");
  phongc::bench::add_bounded(app, "--rounds", options.rounds, 1, 1000, "Interleaved rounds; the median is reported");
  phongc::bench::add_device_option(app, options.device);
  app.add_option("--power", options.power,
                 "The hand-written fp32 shader's x^32: pow, or five squarings as phongc's chain")
      ->check(CLI::IsMember({"pow", "squaring"}))
      ->capture_default_str();
  app.add_option("--handwritten", options.handwritten, "The hand-written GLSL (fp32; the fp64 variant by its defines)")
      ->check(CLI::ExistingFile)
      ->capture_default_str();
  app.add_option("--tier", options.tiers, "The tiers to measure (repeatable)")
      ->check(CLI::IsMember({"fp32", "fp64"}))
      ->capture_default_str();
  app.add_option("--glsl-dir", options.glsl_dir, "Write both shaders' GLSL into this folder");
  phongc::bench::add_csv_option(app, options.csv);
  return phongc::bench::parse_then_run(app, argc, argv, [&] { return phongc::bench::run(options); });
}
