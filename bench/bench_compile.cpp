// bench_compile: what the driver's compile of phongc's shaders costs in the
// light count, beside phongc's own build. For N directional + N point lights
// (bench_support.h lit(), shininess 16 so that every power form applies; with
// --alone also N of each kind alone), per precision tier and specular power
// form (forced: pow = builtin pow, chain = repeated squaring, stable =
// exp/log1p), it
//   - builds the compute probe (emit, compile, optimise, validate: wall
//     clock) and counts its SPIR-V instructions;
//   - creates its pipeline cold (run/timing.h PipelineCreation: the first
//     creation of that module in the process, from an empty VkPipelineCache,
//     with the driver's disk cache off, which the program turns off itself
//     before the device opens), timing vkCreateComputePipelines and the
//     pipeline's first, empty dispatch apart, since a driver may compile in
//     either (lavapipe generates its machine code in the second);
//   - creates it again `--repeats` times from the VkPipelineCache the cold
//     creation filled: what the driver keeps in the process;
//   - on a second device whose Mesa disk cache is on, in a directory of the
//     program's own (made empty, removed at the end), creates it once, which
//     stores it there, and again once every row is done (Mesa writes its
//     cache on a thread of its own: a creation right after the first may not
//     find it yet): what a later run of an application finds on disk;
//   - builds the vertex and fragment shaders users ship and creates their
//     graphics pipeline cold, through one draw of a small sphere.
// One row at a time, in the order printed; nothing is dispatched over
// samples (the throughput of these shaders is bench_accuracy's and
// bench_variants').
//
// bench_compile [--lights 1,4,16,64,256] [--tiers fp16,fp32,fp64] [--forms pow,chain,stable]
//               [--layouts automatic,unrolled,loop] [--alone]
//               [--repeats R] [--no-disk-warm] [--no-graphics] [--csv FILE] [--markdown FILE] [--device NAME]
// The plot comes from the CSV: bench/plot_compile.py (matplotlib); the
// report ends with the command.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analyse/plan.h"
#include "bench_report.h"
#include "bench_support.h"
#include "common/precision.h"
#include "mesh/mesh.h"
#include "pipeline/pipeline.h"
#include "pipeline/render_check.h"
#include "run/render.h"
#include "run/run.h"

#ifndef PHONGC_SOURCE_DIR
#define PHONGC_SOURCE_DIR "."
#endif

namespace phongc::bench {
namespace {

using PowerForm = AnalysisOptions::PowerForm;

// The lights' specular exponent: an integer, so that the chain applies, and
// high enough that each form is a real cost.
constexpr double kShininess = 16;
// The graphics pipeline's draw (draw_small), kRenderSize square.
constexpr std::uint32_t kRenderSize = 16;

struct Form {
  std::string name;
  PowerForm power;
};

// How the lights' code is laid out (AnalysisOptions::baked_form).
struct Layout {
  std::string name;
  AnalysisOptions::ListForm form;
};

std::optional<Layout> layout_named(const std::string& name) {
  using ListForm = AnalysisOptions::ListForm;
  if (name == "automatic") return Layout{name, ListForm::Automatic};
  if (name == "unrolled") return Layout{name, ListForm::Unrolled};
  if (name == "loop") return Layout{name, ListForm::Loop};
  return std::nullopt;
}

std::optional<Form> form_named(const std::string& name) {
  if (name == "pow") return Form{name, PowerForm::Builtin};
  if (name == "chain") return Form{name, PowerForm::Chain};
  if (name == "stable") return Form{name, PowerForm::Stable};
  return std::nullopt;
}

struct Options {
  std::vector<std::size_t> lights = {1, 4, 16, 64, 256};
  std::vector<std::string> tiers = {"fp16", "fp32", "fp64"};
  std::vector<std::string> forms = {"pow", "chain", "stable"};
  std::vector<std::string> layouts = {"automatic"};
  bool alone = false;
  int repeats = 1;
  bool no_disk_warm = false;
  bool no_graphics = false;
  std::string csv, markdown, device;
};

struct Row {
  std::string tier, form, layout;
  std::string power;      // The plan's form, as the analysis made it.
  std::size_t loops = 0;  // The plan's loops over baked lights.
  std::size_t directional = 0, point = 0;
  std::optional<std::string> failure;
  std::size_t instructions = 0;
  double build_s = 0;
  std::optional<PipelineCreation> cold;
  std::vector<PipelineCreation> repeats;      // From the VkPipelineCache the cold creation filled.
  std::optional<PipelineCreation> disk_warm;  // The second creation on the device with the disk cache on.
  std::vector<std::uint32_t> spirv;           // The probe, kept for that second creation.
  probe_abi::ColorFormat format = probe_abi::ColorFormat::Float32;
  std::size_t fragment_instructions = 0;
  double graphics_build_s = 0;
  std::optional<PipelineCreation> graphics;  // Cold, the vertex and fragment shaders' pipeline.
};

// The devices: the renderer's (disk cache off) with a probe runner on it,
// and the disk-warm runner's (Mesa's disk cache on, in `disk_cache_dir`).
struct Devices {
  std::unique_ptr<Renderer> renderer;
  std::unique_ptr<ProbeRunner> runner;
  std::unique_ptr<ProbeRunner> disk_runner;
  std::filesystem::path disk_cache_dir;
  std::string disk_note;  // Why there is no disk runner, when there is none.

  ~Devices() {
    disk_runner.reset();
    std::error_code ignored;
    if (!disk_cache_dir.empty()) std::filesystem::remove_all(disk_cache_dir, ignored);
  }
};

// Opens the second device with Mesa's disk cache on, in a new directory of
// its own: Mesa reads both variables when a device opens. They are put back
// to off afterwards, so that a device opened in place of a broken one has
// the cache off as the first had.
void open_disk_runner(Devices& devices, const Options& options) {
  std::string dir_template = (std::filesystem::temp_directory_path() / "phongc-bench-compile-XXXXXX").string();
  if (::mkdtemp(dir_template.data()) == nullptr) {
    devices.disk_note = "no directory for the disk cache could be made";
    return;
  }
  devices.disk_cache_dir = dir_template;
  ::setenv("MESA_SHADER_CACHE_DISABLE", "false", 1);
  ::setenv("MESA_SHADER_CACHE_DIR", dir_template.c_str(), 1);
  auto opened = ProbeRunner::open(options.device);
  turn_driver_shader_caches_off();
  if (!opened) {
    devices.disk_note = "no second device: " + first_line(opened.errors());
    return;
  }
  if ((*opened)->driver_shader_cache().disk != DriverShaderCache::Disk::On) {
    devices.disk_note = "the driver's disk cache is not Mesa's: " + (*opened)->driver_shader_cache().reason;
    return;
  }
  devices.disk_runner = std::move(*opened);
}

// The draw that creates the scene's graphics pipeline: a small sphere into a
// small image, since only the pipeline's compile is measured.
Result<RenderedImage> draw_small(const Scene& scene, const Plan& plan, const GraphicsShaders& shaders,
                                 Renderer& renderer) {
  static const Mesh sphere = uv_sphere(8, 16);
  RenderSettings settings;
  settings.width = settings.height = kRenderSize;
  auto job = render_job(scene, plan, sphere, settings, shaders, FragmentVariant::Plain);
  if (!job) return job.errors();
  return renderer.render(*job);
}

// What the process does once, at the first build and compile of a kind, is
// no row's cost: glslang builds its tables, and the driver (lavapipe: LLVM)
// initialises on its first pipeline; without this the first row of each
// tier and form was seen paying for it. Warmed in each tier
// and form with warm_up_scene(), so that every row's module is new to the
// process.
void warm_up(const std::vector<Precision>& tiers, const std::vector<Form>& forms, Devices& devices) {
  for (Precision tier : tiers) {
    for (const Form& form : forms) {
      AnalysisOptions analysis;
      analysis.precision = tier;
      analysis.power = form.power;
      auto warmed = warm_up_probe(analysis, {devices.runner.get(), devices.disk_runner.get()});
      if (!warmed || !devices.renderer) continue;
      if (auto shaders = build_graphics_shaders(warmed->plan, warmed->probe.program, BuildOptions{}))
        (void)draw_small(warm_up_scene(), warmed->plan, *shaders, *devices.renderer);
    }
  }
}

Row measure(Precision tier, const Form& form, const Layout& layout, std::size_t directional, std::size_t point,
            Devices& devices, const Options& options) {
  Row row;
  row.tier = std::string(name(tier));
  row.form = form.name;
  row.layout = layout.name;
  row.directional = directional;
  row.point = point;
  const Scene scene = lit(fmt::format("lit_{}_{}", directional, point), directional, point, kShininess);
  AnalysisOptions analysis;
  analysis.precision = tier;
  analysis.power = form.power;
  analysis.baked_form = layout.form;
  auto plan = analyse(scene, analysis);
  if (!plan) {
    row.failure = "analyse: " + first_line(plan.errors());
    return row;
  }
  row.power = power_name(plan->specular_power);
  row.loops = plan->directional_loops.size() + plan->point_loops.size();
  auto [probe, build_s] = time_of([&] { return build_shader(*plan, ShaderStage::Compute, BuildOptions{}); });
  if (!probe) {
    row.failure = "build: " + first_line(probe.errors());
    return row;
  }
  row.build_s = build_s;
  row.instructions = instruction_count(probe->spirv);
  const auto format = probe_color_format(*plan);
  row.format = format;

  auto creations =
      devices.runner->time_pipeline_creations(probe->spirv, options.repeats, ProbeRunner::RepeatCache::Filled, format);
  if (!creations) {
    row.failure = "pipeline: " + first_line(creations.errors());
    return row;
  }
  row.cold = creations->front();
  row.repeats.assign(creations->begin() + 1, creations->end());

  if (devices.disk_runner) {
    // Stores the compile in the cache directory; read back by read_from_disk.
    auto stored =
        devices.disk_runner->time_pipeline_creations(probe->spirv, 0, ProbeRunner::RepeatCache::Empty, format);
    if (!stored) {
      row.failure = "pipeline with the disk cache on: " + first_line(stored.errors());
      return row;
    }
    row.spirv = probe->spirv;
  }

  if (devices.renderer) {
    auto [shaders, graphics_build_s] = time_of([&] { return build_graphics_shaders(*plan, BuildOptions{}); });
    if (!shaders) {
      row.failure = "graphics build: " + first_line(shaders.errors());
      return row;
    }
    row.graphics_build_s = graphics_build_s;
    row.fragment_instructions = instruction_count(shaders->fragment.spirv);
    auto image = draw_small(scene, *plan, *shaders, *devices.renderer);
    if (!image) {
      row.failure = "render: " + first_line(image.errors());
      return row;
    }
    row.graphics = image->pipeline_creation;
  }
  return row;
}

// The creation of each row's probe that finds its compile in the disk cache.
void read_from_disk(std::vector<Row>& rows, ProbeRunner& disk_runner) {
  for (Row& r : rows) {
    if (r.failure || r.spirv.empty()) continue;
    auto again = disk_runner.time_pipeline_creations(r.spirv, 0, ProbeRunner::RepeatCache::Empty, r.format);
    if (!again) {
      r.failure = "pipeline from the disk cache: " + first_line(again.errors());
      continue;
    }
    r.disk_warm = again->front();
    fmt::print(stderr, "{} {} {} {}D + {}P from the disk cache: create {:.1f} + first use {:.1f} ms\n", r.tier, r.form,
               r.layout, r.directional, r.point, r.disk_warm->seconds * 1e3, r.disk_warm->first_use_seconds * 1e3);
  }
}

std::string ms_text(double seconds) { return ms_cell(seconds).shown; }

Table table_of(const std::vector<Row>& rows, const DriverShaderCache& cache) {
  std::vector<Column> columns = {
      {"tier", "tier"},
      {"form", "form"},
      {"", "power"},
      {"lights' code", "layout"},
      {"", "baked_loops"},
      {"lights", ""},
      {"", "directional"},
      {"", "point"},
      {"SPIR-V instructions", "spirv_instructions", Align::Right},
      {"build ms", "build_ms", Align::Right},
      {"create ms", "create_ms", Align::Right},
      {"first use ms", "first_use_ms", Align::Right},
      {"driver compile ms (cold)", "compile_ms", Align::Right},
      {"", "compile_cold"},
      {"again, filled VkPipelineCache, ms", "repeat_compile_ms", Align::Right},
      {"from the disk cache, ms", "disk_warm_compile_ms", Align::Right},
      {"", "fragment_instructions"},
      {"graphics build ms", "graphics_build_ms", Align::Right},
      {"graphics compile ms (cold)", "graphics_compile_ms", Align::Right},
      {"", "graphics_create_ms"},
      {"", "graphics_first_use_ms"},
      {"", "status"},
  };
  const std::size_t column_count = columns.size();
  Table table(std::move(columns));
  for (const Row& r : rows) {
    const std::string code = r.loops == 0 ? "unrolled" : fmt::format("{} loop{}", r.loops, r.loops == 1 ? "" : "s");
    std::vector<Cell> cells = {r.tier,
                               r.form,
                               Cell("", r.power),
                               Cell(r.layout == "automatic" ? code : fmt::format("{} ({})", code, r.layout), r.layout),
                               Cell("", std::to_string(r.loops)),
                               Cell(fmt::format("{}D + {}P", r.directional, r.point), ""),
                               std::to_string(r.directional),
                               std::to_string(r.point)};
    if (r.failure) {
      add_failure_cells(cells, *r.failure, column_count - cells.size() - 1);
      cells.push_back(status_cell(r.failure));
      table.add(std::move(cells));
      continue;
    }
    cells.push_back(std::to_string(r.instructions));
    cells.push_back(ms_cell(r.build_s));
    cells.push_back(ms_cell(r.cold->seconds));
    cells.push_back(ms_cell(r.cold->first_use_seconds));
    Cell total = ms_cell(r.cold->total_seconds());
    if (!cold(*r.cold, cache)) total.shown += " (not cold)";
    cells.push_back(std::move(total));
    cells.push_back(Cell("", cold(*r.cold, cache) ? "true" : "false"));
    std::vector<double> repeats;
    for (const PipelineCreation& p : r.repeats) repeats.push_back(p.total_seconds());
    cells.push_back(repeats.empty() ? Cell() : ms_cell(median(repeats)));
    cells.push_back(r.disk_warm ? ms_cell(r.disk_warm->total_seconds()) : Cell());
    if (r.graphics) {
      cells.push_back(Cell("", std::to_string(r.fragment_instructions)));
      cells.push_back(ms_cell(r.graphics_build_s));
      Cell graphics = ms_cell(r.graphics->total_seconds());
      if (!cold(*r.graphics, cache)) graphics.shown += " (not cold)";
      cells.push_back(std::move(graphics));
      cells.push_back(Cell("", ms_cell(r.graphics->seconds).csv));
      cells.push_back(Cell("", ms_cell(r.graphics->first_use_seconds).csv));
    } else {
      cells.resize(cells.size() + 5);
    }
    cells.push_back(status_cell(std::nullopt));
    table.add(std::move(cells));
  }
  return table;
}

// Each count as N + N, and with `alone` also N + 0 and 0 + N.
std::vector<std::pair<std::size_t, std::size_t>> light_counts(const Options& options) {
  std::vector<std::pair<std::size_t, std::size_t>> counts;
  for (std::size_t n : options.lights) counts.push_back({n, n});
  if (options.alone) {
    for (std::size_t n : options.lights) counts.push_back({n, 0});
    for (std::size_t n : options.lights) counts.push_back({0, n});
  }
  return counts;
}

// Each name as `parse` reads it; nullopt, having said which, for one it does not know.
template <typename Parse>
auto parsed(const std::vector<std::string>& names, Parse parse, const char* what, const char* allowed)
    -> std::optional<std::vector<typename decltype(parse(std::string()))::value_type>> {
  std::vector<typename decltype(parse(std::string()))::value_type> out;
  for (const auto& n : names) {
    auto value = parse(n);
    if (!value) {
      fmt::print(stderr, "bench_compile: unknown {} '{}' ({})\n", what, n, allowed);
      return std::nullopt;
    }
    out.push_back(*value);
  }
  return out;
}

int run(const Options& options) {
  const RunRecord record;
  const auto parsed_tiers = parsed(options.tiers, parse_precision, "tier", "fp16, fp32, fp64");
  const auto parsed_forms = parsed(options.forms, form_named, "power form", "pow, chain, stable");
  const auto parsed_layouts = parsed(options.layouts, layout_named, "layout", "automatic, unrolled, loop");
  if (!parsed_tiers || !parsed_forms || !parsed_layouts) return 2;
  const auto& tiers = *parsed_tiers;
  const auto& forms = *parsed_forms;
  const auto& layouts = *parsed_layouts;

  // Before the first device opens: Mesa reads it then.
  turn_driver_shader_caches_off();
  Devices devices;
  if (!options.no_graphics) {
    auto renderer = Renderer::open(options.device);
    if (!renderer) {
      fmt::print(stderr, "bench_compile: no Vulkan device: {}\n", format(renderer.errors()));
      return 1;
    }
    devices.renderer = std::move(*renderer);
    auto runner = devices.renderer->probe_runner();
    if (!runner) {
      fmt::print(stderr, "bench_compile: no probe runner: {}\n", format(runner.errors()));
      return 1;
    }
    devices.runner = std::move(*runner);
  } else {
    auto runner = ProbeRunner::open(options.device);
    if (!runner) {
      fmt::print(stderr, "bench_compile: no Vulkan device: {}\n", format(runner.errors()));
      return 1;
    }
    devices.runner = std::move(*runner);
  }
  const DriverShaderCache cache = devices.runner->driver_shader_cache();
  if (options.no_disk_warm) devices.disk_note = "--no-disk-warm";
  else open_disk_runner(devices, options);

  warm_up(tiers, forms, devices);

  std::vector<Row> rows;
  const auto counts = light_counts(options);
  const std::size_t total = tiers.size() * forms.size() * layouts.size() * counts.size();
  for (Precision tier : tiers) {
    for (const Form& form : forms) {
      for (const auto& [directional, point] : counts) {
        for (const Layout& layout : layouts) {
          const auto [row, seconds] =
              time_of([&] { return measure(tier, form, layout, directional, point, devices, options); });
          rows.push_back(row);
          const Row& r = rows.back();
          const std::string what = fmt::format("[{}/{}] {} {} {} {}D + {}P", rows.size(), total, r.tier, r.form,
                                               r.layout, r.directional, r.point);
          if (r.failure) {
            fmt::print(stderr, "{}: FAILED: {}\n", what, *r.failure);
            continue;
          }
          fmt::print(stderr, "{}: {} instructions, build {} ms, create {} + first use {} = {} ms{} ({:.1f} s)\n", what,
                     r.instructions, ms_text(r.build_s), ms_text(r.cold->seconds), ms_text(r.cold->first_use_seconds),
                     ms_text(r.cold->total_seconds()),
                     r.graphics ? fmt::format(", graphics {} ms", ms_text(r.graphics->total_seconds())) : "", seconds);
        }
      }
    }
  }
  if (devices.disk_runner) read_from_disk(rows, *devices.disk_runner);

  std::string md;
  md += fmt::format(
      "Device: {}; N directional + N point lights (bench_support.h lit(), shininess {}), the power "
      "form forced; lights' code = how the plan lays the lights out (unrolled, or loops over "
      "constant arrays of baked lights with the same terms), the layout asked for in parentheses "
      "unless the analysis chose\n",
      devices.runner->device_name(), kShininess);
  md += record.host() + "\n";
  md += fmt::format(
      "Driver's shader cache on disk: {} ({}), turned off by the benchmark before the device opened. Times on the "
      "host's steady clock: build = phongc's build of the compute probe (emit, compile, optimise, validate); create "
      "= vkCreateComputePipelines from an empty VkPipelineCache; first use = the pipeline's first dispatch, of no "
      "samples (where lavapipe generates the machine code); driver compile = create + first use, cold = the first "
      "creation of that module in the process with the disk cache off; again = the median of {} more, each from "
      "the VkPipelineCache the cold one filled; from the disk cache = a creation on a device whose Mesa disk cache "
      "is on, in a new directory ({}), once every row had stored its compile there; graphics = the scene's vertex "
      "and fragment shaders, built linked, "
      "and their graphics pipeline's create + first use (one triangle of a {}x{} draw), cold\n\n",
      name(cache.disk), cache.reason, options.repeats,
      devices.disk_runner ? devices.disk_runner->driver_shader_cache().reason : "not measured: " + devices.disk_note,
      kRenderSize, kRenderSize);
  const Table table = table_of(rows, cache);
  md += table.markdown();
  const std::string script = (std::filesystem::path(PHONGC_SOURCE_DIR) / "bench" / "plot_compile.py").string();
  md += options.csv.empty()
            ? fmt::format("\nPlot: write the rows with --csv FILE, then python3 {} FILE PLOT.png\n", script)
            : fmt::format("\nPlot: python3 {} {} PLOT.png\n", script, options.csv);
  md += "\n" + record.total() + "\n";
  fmt::print("{}", md);

  int status = std::any_of(rows.begin(), rows.end(), [](const Row& r) { return r.failure.has_value(); }) ? 1 : 0;
  if (!options.markdown.empty() && !write_file(options.markdown, md, "bench_compile")) status = 1;
  if (!options.csv.empty() && !write_file(options.csv, table.csv(), "bench_compile")) status = 1;
  return status;
}

void add_options(CLI::App& app, Options& options) {
  app.add_option("--lights", options.lights, "Light counts N: N directional + N point lights each")
      ->delimiter(',')
      ->check(CLI::Range(std::size_t{0}, std::size_t{4096}))
      ->capture_default_str();
  app.add_option("--tiers", options.tiers, "Precision tiers")->delimiter(',')->capture_default_str();
  app.add_option("--forms", options.forms, "Specular power forms: pow (builtin), chain, stable")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--layouts", options.layouts,
                 "The lights' code: automatic (the analysis's), unrolled, loop (every group of two or more baked "
                 "lights with the same terms)")
      ->delimiter(',')
      ->capture_default_str();
  app.add_flag("--alone", options.alone, "Also N directional lights alone and N point lights alone");
  add_bounded(app, "--repeats", options.repeats, 0, 100,
              "Creations after the cold one, from the VkPipelineCache it filled (the median is reported)");
  app.add_flag("--no-disk-warm", options.no_disk_warm,
               "Skip the creations on a second device with Mesa's disk cache on");
  app.add_flag("--no-graphics", options.no_graphics, "Skip the graphics pipeline of the vertex and fragment shaders");
  add_csv_option(app, options.csv);
  app.add_option("--markdown", options.markdown, "Also write the report (as printed) to this file");
  add_device_option(app, options.device);
}

}  // namespace
}  // namespace phongc::bench

int main(int argc, char** argv) {
  return phongc::bench::bench_main(argc, argv,
                                   "The driver's compile of phongc's shaders (pipeline creation, cold and warm) "
                                   "against the light count, per precision tier and specular power form",
                                   phongc::bench::add_options, phongc::bench::run);
}
