// bench_optimise: what SPIRV-Tools' optimisation costs in the light count.
// For scenes of N directional + N point lights (bench_support.h lit()), emits
// and compiles the shader once, then times in every repetition, interleaved:
//   SPIRV-Tools  what phongc ran before, SPIRV-Tools' defaults throughout:
//                validate, an Optimizer with SPIRV-Tools' own list whose Run
//                validates the input again, validate the output;
//   phongc       optimise_and_validate: phongc's list, the input validated
//                once, the validator naming no ids (optimise.cpp);
// and with --passes, each pass of both lists alone: run_passes with that one
// flag on the module the passes before it gave, less run_passes with no flag
// on the same module (parsing and writing the module, which each call pays).
// Times are the thread's CPU time (on a shared machine the wall time also
// counts the other processes): a warm-up, then the median of the repetitions.
// With --run, the compute probes of both lists are also timed on the Vulkan
// device, the two alternating.
//
// bench_optimise [--lights 8,16,32,64,128] [--precision fp32] [--stage frag] [--level O] [--shininess 32]
//                [--warmup 1] [--repetitions 5] [--passes] [--top 8]
//                [--run] [--run-lights 8,32,64] [--samples N] [--device NAME]
#include <fmt/format.h>
#include <time.h>
#include <CLI/CLI.hpp>
#include <spirv-tools/libspirv.hpp>
#include <spirv-tools/optimizer.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "analyse/plan.h"
#include "bench_report.h"
#include "bench_support.h"
#include "compare/spread.h"
#include "compile/compile.h"
#include "emit/emit.h"
#include "graph/lower.h"
#include "optimise/optimise.h"
#include "pipeline/pipeline.h"
#include "run/run.h"
#include "scene/scene.h"
#include "spirv/module.h"

namespace phongc::bench {
namespace {

struct Options {
  std::vector<std::size_t> lights = {8, 16, 32, 64, 128};
  std::vector<std::string> precisions = {"fp32"};
  std::string stage = "frag";
  std::string level = "O";
  double shininess = 32;
  int warmup = 1;
  int repetitions = 5;
  bool passes = false;
  std::size_t top = 8;
  bool run = false;
  std::vector<std::size_t> run_lights = {8, 32, 64};
  std::size_t samples = 1u << 18;
  std::string device;
};

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

template <class F>
double cpu_seconds_of(F&& f) {
  const double start = thread_cpu_seconds();
  f();
  return thread_cpu_seconds() - start;
}

// The log-log slope between two sizes: 1 is linear, 2 quadratic.
double slope(double t0, double t1, std::size_t n0, std::size_t n1) {
  return std::log(t1 / t0) / std::log(static_cast<double>(n1) / static_cast<double>(n0));
}

std::string lights_label(std::size_t n) { return fmt::format("{}+{}", n, n); }

// One size: the unoptimised module and what both lists make of it.
struct Size {
  std::size_t n = 0;
  std::size_t instructions_in = 0;
  std::size_t instructions_stock = 0;
  std::size_t instructions_phongc = 0;
  bool same_module = false;
  Spread stock, phongc;
  Spread stock_validate, phongc_validate;  // The input, once.
  // By pass name (a pass that runs several times summed), per list.
  std::map<std::string, double> stock_passes, phongc_passes;
  std::map<std::string, int> stock_runs, phongc_runs;
};

const char* list_name(PassList list) { return list == PassList::Phongc ? "phongc" : "SPIRV-Tools"; }

// What phongc ran before: SPIRV-Tools' defaults throughout (the list, a
// validator that names ids, Optimizer::Run validating the input again), for
// phongc's default target (kDefaultTargetEnv), the one unoptimised() compiles for.
Result<std::vector<std::uint32_t>> stock_optimise_and_validate(const std::vector<std::uint32_t>& spirv,
                                                               OptimisationLevel level) {
  const spvtools::SpirvTools tools(spirv::tools_env(kDefaultTargetEnv));
  if (!tools.Validate(spirv)) return make<diag::InvalidSpirv>("the compiled module", "");
  spvtools::Optimizer optimizer(spirv::tools_env(kDefaultTargetEnv));
  if (level == OptimisationLevel::Performance) optimizer.RegisterPerformancePasses();
  else optimizer.RegisterSizePasses();
  std::vector<std::uint32_t> optimised;
  if (!optimizer.Run(spirv.data(), spirv.size(), &optimised)) return make<diag::OptimiserFailed>("");
  if (!tools.Validate(optimised)) return make<diag::InvalidSpirv>("the optimised module", "");
  return optimised;
}

bool stock_validate(const std::vector<std::uint32_t>& spirv) {
  return spvtools::SpirvTools(spirv::tools_env(kDefaultTargetEnv)).Validate(spirv);
}

// One repetition of every pass of `passes` alone, in order; adds each pass's
// time (less the parse and write of its input) to `seconds` by name.
bool time_passes(const std::vector<std::uint32_t>& spirv, const std::vector<std::string>& passes,
                 std::vector<std::map<std::string, double>>& seconds) {
  std::map<std::string, double> by_name;
  std::vector<std::uint32_t> module = spirv;
  for (const auto& pass : passes) {
    Result<std::vector<std::uint32_t>> out = std::vector<std::uint32_t>{};
    const double with_pass = cpu_seconds_of([&] { out = run_passes(module, {pass}); });
    const double without = cpu_seconds_of([&] { (void)run_passes(module, {}); });
    if (!out) {
      fmt::print(stderr, "bench_optimise: {}: {}\n", pass, first_line(out.errors()));
      return false;
    }
    by_name[pass.substr(2)] += std::max(0.0, with_pass - without);
    module = std::move(*out);
  }
  seconds.push_back(std::move(by_name));
  return true;
}

std::map<std::string, int> runs_by_name(const std::vector<std::string>& passes) {
  std::map<std::string, int> runs;
  for (const auto& pass : passes) ++runs[pass.substr(2)];
  return runs;
}

std::map<std::string, double> medians(const std::vector<std::map<std::string, double>>& reps) {
  std::map<std::string, std::vector<double>> all;
  for (const auto& rep : reps)
    for (const auto& [name, s] : rep) all[name].push_back(s);
  std::map<std::string, double> out;
  for (const auto& [name, v] : all) out[name] = median(v);
  return out;
}

Result<std::vector<std::uint32_t>> unoptimised(const Scene& scene, Precision precision, ShaderStage stage) {
  auto plan = analyse(scene, AnalysisOptions{.precision = precision});
  if (!plan) return plan.errors();
  auto glsl = emit_glsl(*plan, graph::lower(*plan), stage);
  if (!glsl) return glsl.errors();
  return compile_glsl(*glsl, stage);
}

bool measure(const Options& options, std::size_t n, Precision precision, ShaderStage stage, OptimisationLevel level,
             Size& size) {
  size.n = n;
  auto spirv = unoptimised(lit(lights_label(n), n, n, options.shininess), precision, stage);
  if (!spirv) {
    fmt::print(stderr, "bench_optimise: {}: {}\n", lights_label(n), first_line(spirv.errors()));
    return false;
  }
  size.instructions_in = instruction_count(*spirv);
  std::vector<double> stock, phongc, stock_validate_s, phongc_validate_s;
  std::vector<std::map<std::string, double>> stock_passes, phongc_passes;
  const auto stock_list = optimisation_passes(level, PassList::SpirvTools);
  const auto phongc_list = optimisation_passes(level, PassList::Phongc);
  for (int r = -options.warmup; r < options.repetitions; ++r) {
    Result<std::vector<std::uint32_t>> a = std::vector<std::uint32_t>{}, b = a, v = a;
    const double ta = cpu_seconds_of([&] { a = stock_optimise_and_validate(*spirv, level); });
    const double tb = cpu_seconds_of([&] { b = optimise_and_validate(*spirv, level); });
    bool stock_valid = false;
    const double tsv = cpu_seconds_of([&] { stock_valid = stock_validate(*spirv); });
    const double tv = cpu_seconds_of([&] { v = optimise_and_validate(*spirv, OptimisationLevel::None); });
    if (!stock_valid) v = make<diag::InvalidSpirv>("the compiled module", "");
    if (!a || !b || !v) {
      fmt::print(stderr, "bench_optimise: {}: {}\n", lights_label(n), first_line((!a ? a : !b ? b : v).errors()));
      return false;
    }
    if (r < 0) {
      size.instructions_stock = instruction_count(*a);
      size.instructions_phongc = instruction_count(*b);
      size.same_module = *a == *b;
      continue;
    }
    stock.push_back(ta);
    phongc.push_back(tb);
    stock_validate_s.push_back(tsv);
    phongc_validate_s.push_back(tv);
    if (options.passes &&
        !(time_passes(*spirv, stock_list, stock_passes) && time_passes(*spirv, phongc_list, phongc_passes)))
      return false;
  }
  size.stock = spread_of(stock);
  size.phongc = spread_of(phongc);
  size.stock_validate = spread_of(stock_validate_s);
  size.phongc_validate = spread_of(phongc_validate_s);
  if (options.passes) {
    size.stock_passes = medians(stock_passes);
    size.phongc_passes = medians(phongc_passes);
    size.stock_runs = runs_by_name(stock_list);
    size.phongc_runs = runs_by_name(phongc_list);
  }
  fmt::print(stderr, "  {}: {} instructions in; SPIRV-Tools {:.1f} ms, phongc {:.1f} ms\n", lights_label(n),
             size.instructions_in, size.stock.median * 1e3, size.phongc.median * 1e3);
  return true;
}

std::string ms(const Spread& s) {
  return fmt::format("{:.1f} ({:.1f}–{:.1f})", s.median * 1e3, s.min * 1e3, s.max * 1e3);
}

// Per light: N directional + N point are 2N lights.
double per_light_ms(double seconds, std::size_t n) { return seconds * 1e3 / static_cast<double>(2 * n); }

void print_totals(const std::vector<Size>& sizes) {
  fmt::print(
      "| lights | instructions in | out: SPIRV-Tools / phongc | same module | SPIRV-Tools ms (min–max) | "
      "ms/light | slope | phongc ms (min–max) | ms/light | slope | validating the input once, ms: SPIRV-Tools' "
      "defaults / phongc |\n");
  fmt::print("|---|--:|--:|---|--:|--:|--:|--:|--:|--:|--:|\n");
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    const Size& s = sizes[i];
    auto slope_of = [&](auto member) {
      if (i == 0) return std::string("");
      return fmt::format("{:.2f}", slope((sizes[i - 1].*member).median, (s.*member).median, sizes[i - 1].n, s.n));
    };
    fmt::print("| {} | {} | {} / {} | {} | {} | {:.2f} | {} | {} | {:.2f} | {} | {:.1f} / {:.1f} |\n",
               lights_label(s.n), s.instructions_in, s.instructions_stock, s.instructions_phongc,
               s.same_module ? "yes" : "NO", ms(s.stock), per_light_ms(s.stock.median, s.n), slope_of(&Size::stock),
               ms(s.phongc), per_light_ms(s.phongc.median, s.n), slope_of(&Size::phongc), s.stock_validate.median * 1e3,
               s.phongc_validate.median * 1e3);
  }
}

// The `top` costliest passes of one list at the largest size, with their time
// at every size, per light at the largest, and the slopes between sizes.
void print_passes(const std::vector<Size>& sizes, PassList list, std::size_t top) {
  auto passes_of = [list](const Size& s) -> const std::map<std::string, double>& {
    return list == PassList::Phongc ? s.phongc_passes : s.stock_passes;
  };
  const Size& last = sizes.back();
  std::vector<std::pair<double, std::string>> ranked;
  double sum = 0;
  for (const auto& [name, s] : passes_of(last)) {
    ranked.emplace_back(s, name);
    sum += s;
  }
  std::sort(ranked.rbegin(), ranked.rend());
  if (ranked.size() > top) ranked.resize(top);
  fmt::print(
      "\n{}'s passes, the {} costliest at {} (a pass that runs several times summed; all passes together: "
      "{:.1f} ms there), ms:\n\n",
      list_name(list), ranked.size(), lights_label(last.n), sum * 1e3);
  std::string header = "| pass | runs |";
  std::string rule = "|---|--:|";
  for (const Size& s : sizes) {
    header += fmt::format(" {} |", lights_label(s.n));
    rule += "--:|";
  }
  header += fmt::format(" ms/light at {} | slopes |", lights_label(last.n));
  rule += "--:|---|";
  fmt::print("{}\n{}\n", header, rule);
  const auto& runs = list == PassList::Phongc ? last.phongc_runs : last.stock_runs;
  for (const auto& [seconds, name] : ranked) {
    std::string line = fmt::format("| {} | {} |", name, runs.at(name));
    std::string slopes;
    for (std::size_t i = 0; i < sizes.size(); ++i) {
      const double t = passes_of(sizes[i]).at(name);
      line += fmt::format(" {:.2f} |", t * 1e3);
      if (i > 0) {
        const double t0 = passes_of(sizes[i - 1]).at(name);
        slopes += (i > 1 ? " " : "") +
                  (t0 > 0 && t > 0 ? fmt::format("{:.2f}", slope(t0, t, sizes[i - 1].n, sizes[i].n)) : "-");
      }
    }
    fmt::print("{} {:.3f} | {} |\n", line, per_light_ms(seconds, last.n), slopes);
  }
}

// --run: both lists' compute probes timed on the device, alternating, each
// round a warm-up dispatch and the median of three; each module first judged
// on the built-in spread against the oracle and its bound (verify_probe),
// its verdict printed beside its time.
int run_probes(const Options& options, OptimisationLevel level) {
  auto runner = ProbeRunner::open(options.device);
  if (!runner) {
    fmt::print(stderr, "bench_optimise: no Vulkan device: {}\n", format(runner.errors()));
    return 1;
  }
  const std::vector<Sample> samples = timing_samples(options.samples);
  fmt::print(
      "\nThe compute probe on {}, {} samples; per list the median over {} rounds (min–max) of each round's "
      "median of 3 dispatches, the lists alternating:\n\n",
      (*runner)->device_name(), options.samples, options.repetitions);
  fmt::print(
      "| lights | same module | instructions: SPIRV-Tools / phongc | SPIRV-Tools ms | phongc ms | "
      "SPIRV-Tools samples/s | phongc samples/s | check: SPIRV-Tools / phongc |\n"
      "|---|---|--:|--:|--:|--:|--:|---|\n");
  for (std::size_t n : options.run_lights) {
    const Scene scene = lit(lights_label(n), n, n, options.shininess);
    auto spirv = unoptimised(scene, Precision::Fp32, ShaderStage::Compute);
    if (!spirv) {
      fmt::print(stderr, "bench_optimise: {}: {}\n", lights_label(n), first_line(spirv.errors()));
      return 1;
    }
    auto stock = stock_optimise_and_validate(*spirv, level);
    auto phongc = optimise_and_validate(*spirv, level);
    if (!stock || !phongc) {
      fmt::print(stderr, "bench_optimise: {}: {}\n", lights_label(n), first_line((!stock ? stock : phongc).errors()));
      return 1;
    }
    const auto plan = analyse(scene, AnalysisOptions{.precision = Precision::Fp32});
    std::vector<std::string> verdicts;
    for (const auto* module : {&*stock, &*phongc}) {
      auto v = verify_probe(scene, *plan, BuiltShader{ShaderStage::Compute, {}, *module, nullptr}, sample_spread(scene),
                            **runner);
      if (!v) {
        fmt::print(stderr, "bench_optimise: check: {}\n", first_line(v.errors()));
        return 1;
      }
      verdicts.push_back(describe(verdict_of(*v)));
    }
    std::vector<double> a, b;
    for (int r = 0; r < options.repetitions; ++r) {
      for (auto [module, into] : {std::pair{&*stock, &a}, std::pair{&*phongc, &b}}) {
        auto timing = (*runner)->time_dispatches(*module, samples, {}, 1, 3);
        if (!timing) {
          fmt::print(stderr, "bench_optimise: timing: {}\n", first_line(timing.errors()));
          return 1;
        }
        into->push_back(median(timing->seconds));
      }
    }
    const Spread sa = spread_of(a), sb = spread_of(b);
    const double count = static_cast<double>(samples.size());
    fmt::print("| {} | {} | {} / {} | {} | {} | {:.3e} | {:.3e} | {} / {} |\n", lights_label(n),
               *stock == *phongc ? "yes" : "NO", instruction_count(*stock), instruction_count(*phongc), ms(sa), ms(sb),
               count / sa.median, count / sb.median, verdicts[0], verdicts[1]);
  }
  return 0;
}

int run(const Options& options) {
  const std::map<std::string, ShaderStage> stages = {
      {"frag", ShaderStage::Fragment}, {"vert", ShaderStage::Vertex}, {"comp", ShaderStage::Compute}};
  const ShaderStage stage = stages.at(options.stage);
  const OptimisationLevel level = options.level == "Os" ? OptimisationLevel::Size : OptimisationLevel::Performance;
  fmt::print("{}; -{}; {} shader; N directional + N point lights (bench_support.h lit()), shininess {}\n",
             spvSoftwareVersionString(), options.level, options.stage, options.shininess);
  fmt::print("Thread CPU time; {} warm-up, median of {} repetitions; {} hardware threads, load average {} at start\n",
             options.warmup, options.repetitions, std::thread::hardware_concurrency(), load_average());
  for (const auto& precision_name : options.precisions) {
    const Precision precision = parse_precision(precision_name).value_or(Precision::Fp32);  // --precision checks each.
    fmt::print(stderr, "{}\n", precision_name);
    std::vector<Size> sizes;
    for (std::size_t n : options.lights) {
      Size size;
      if (!measure(options, n, precision, stage, level, size)) return 1;
      sizes.push_back(std::move(size));
    }
    fmt::print(
        "\n{}, optimise and validate (ms per light: per each of the 2N lights; slope: log-log, against the "
        "size before):\n\n",
        precision_name);
    print_totals(sizes);
    if (options.passes) {
      print_passes(sizes, PassList::SpirvTools, options.top);
      print_passes(sizes, PassList::Phongc, options.top);
    }
  }
  fmt::print("\nLoad average at the end: {}\n", load_average());
  return options.run ? run_probes(options, level) : 0;
}

void add_options(CLI::App& app, Options& options) {
  const auto light_counts = [&](const std::string& name, std::vector<std::size_t>& counts, const std::string& help) {
    app.add_option(name, counts, help)
        ->delimiter(',')
        ->check(CLI::Range(std::size_t{1}, std::size_t{256}))
        ->capture_default_str();
  };
  light_counts("--lights", options.lights, "N for the scenes of N directional + N point lights");
  app.add_option("--precision", options.precisions, "Tiers to measure")
      ->delimiter(',')
      ->check(CLI::IsMember(precision_names()))
      ->capture_default_str();
  app.add_option("--stage", options.stage, "Which shader")
      ->check(CLI::IsMember({"frag", "vert", "comp"}))
      ->capture_default_str();
  app.add_option("--level", options.level, "O (performance) or Os (size)")
      ->check(CLI::IsMember({"O", "Os"}))
      ->capture_default_str();
  app.add_option("--shininess", options.shininess, "The material's shininess (an integer: the multiplication chain)")
      ->capture_default_str();
  add_bounded(app, "--warmup", options.warmup, 1, 100, "Untimed repetitions first");
  add_bounded(app, "--repetitions", options.repetitions, 1, 1000, "Timed repetitions; the median is reported");
  app.add_flag("--passes", options.passes, "Also time every pass of both lists alone");
  app.add_option("--top", options.top, "With --passes: how many passes to list")->capture_default_str();
  app.add_flag("--run", options.run, "Also time both lists' compute probes on the Vulkan device");
  light_counts("--run-lights", options.run_lights, "With --run: N for the probes");
  add_bounded(app, "--samples", options.samples, std::size_t{1}, std::size_t{1} << 26,
              "With --run: samples per dispatch");
  add_device_option(app, options.device, "With --run: ");
}

}  // namespace
}  // namespace phongc::bench

int main(int argc, char** argv) {
  return phongc::bench::bench_main(argc, argv,
                                   "Times SPIRV-Tools' optimisation of phongc's shaders against the light count",
                                   phongc::bench::add_options, phongc::bench::run);
}
