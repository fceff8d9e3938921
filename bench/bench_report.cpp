#include "bench_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <thread>

namespace phongc::bench {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

namespace {
// A markdown cell: a '|' in a failure's text would split it.
std::string markdown_cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    out += c == '\n' ? ' ' : c;
  }
  return out;
}
}  // namespace

std::string Table::markdown() const {
  std::string heading = "|", rule = "|";
  for (const Column& c : columns_) {
    if (c.heading.empty()) continue;
    heading += fmt::format(" {} |", markdown_cell(c.heading));
    rule += c.align == Align::Right ? "--:|" : "---|";
  }
  std::string out = heading + "\n" + rule + "\n";
  for (const auto& row : rows_) {
    std::string line = "|";
    for (std::size_t i = 0; i < columns_.size(); ++i) {
      if (columns_[i].heading.empty()) continue;
      line += fmt::format(" {} |", i < row.size() ? markdown_cell(row[i].shown) : "");
    }
    out += line + "\n";
  }
  return out;
}

std::string Table::csv() const {
  std::vector<std::string> names;
  for (const Column& c : columns_)
    if (!c.csv_name.empty()) names.push_back(csv_field(c.csv_name));
  std::string out = fmt::format("{}\n", fmt::join(names, ","));
  for (const auto& row : rows_) {
    std::vector<std::string> fields;
    for (std::size_t i = 0; i < columns_.size(); ++i)
      if (!columns_[i].csv_name.empty()) fields.push_back(i < row.size() ? csv_field(row[i].csv) : "");
    out += fmt::format("{}\n", fmt::join(fields, ","));
  }
  return out;
}

void add_failure_cells(std::vector<Cell>& cells, const std::string& failure, std::size_t columns) {
  cells.push_back(Cell("failed: " + failure, ""));
  cells.resize(cells.size() + columns - 1);
}

void add_spread_cells(std::vector<Cell>& cells, const Spread& seconds, double unit, int shown, int csv) {
  for (double v : {seconds.median, seconds.min, seconds.max})
    cells.push_back({fmt::format("{:.{}f}", v * unit, shown), fmt::format("{:.{}f}", v * unit, csv)});
}

Cell ratio_cell(std::optional<double> ratio) {
  if (!ratio) return Cell("n/a", "");
  return Cell(fmt::format("{:.2f}x", *ratio), fmt::format("{:.4f}", *ratio));
}

Cell status_cell(const std::optional<std::string>& failure) { return Cell("", failure ? "failed: " + *failure : "ok"); }

bool write_file(const std::string& path, const std::string& text, std::string_view program) {
  std::ofstream out(path);
  out << text;
  if (out) return true;
  fmt::print(stderr, "{}: could not write {}\n", program, path);
  return false;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 == 1 ? v[m] : (v[m - 1] + v[m]) / 2;
}

Spread spread_of(const std::vector<double>& seconds) {
  const auto [lo, hi] = std::minmax_element(seconds.begin(), seconds.end());
  return {median(seconds), *lo, *hi};
}

void warm_up(std::chrono::milliseconds duration, const std::function<bool()>& dispatch) {
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - start < duration)
    if (!dispatch()) break;
}

void time_interleaved(const std::vector<Timed*>& entries, int rounds,
                      const std::function<Measurement(std::size_t entry, int round)>& measure) {
  for (int round = 0; round < rounds; ++round) {
    for (std::size_t i = 0; i < entries.size(); ++i) {
      Timed& entry = *entries[i];
      if (entry.failure) continue;
      Measurement m = measure(i, round);
      if (auto* seconds = std::get_if<double>(&m)) entry.seconds.push_back(*seconds);
      else entry.failure = std::move(std::get<std::string>(m));
    }
  }
}

std::string Clocks::text() const {
  if (clocks_.empty()) return "none (nothing timed)";
  return fmt::format("{}", fmt::join(clocks_, " / "));
}

Verdict verdict_of(const Verification& v) { return {v.passed(), v.bound, v.comparison.failures}; }

Verdict verdict_of(const RenderVerification& r) { return {r.passed(), r.bound, 0}; }

std::vector<Column> verdict_columns() {
  return {{"check: oracle and bound", "verdict"}, {"worst of bound", "worst_bound_ratio", Align::Right}};
}

namespace {
std::string failures_of(const Verdict& verdict) {
  std::string text = fmt::format("{}/{} outside the bound", verdict.bound.outside_bound, verdict.bound.checked);
  if (verdict.over_tolerance > 0) text += fmt::format(", {} over the tolerance", verdict.over_tolerance);
  return text;
}
}  // namespace

std::vector<Cell> verdict_cells(const Verdict& verdict) {
  return {verdict.passed ? Cell("pass") : Cell("FAIL: " + failures_of(verdict)),
          Cell(fmt::format("{:.3g}", verdict.bound.worst_bound_ratio),
               fmt::format("{:.6g}", verdict.bound.worst_bound_ratio))};
}

void add_verdict_cells(std::vector<Cell>& cells, const std::optional<Verdict>& verdict) {
  if (!verdict) {
    cells.resize(cells.size() + 2);
    return;
  }
  for (Cell& c : verdict_cells(*verdict)) cells.push_back(std::move(c));
}

std::string describe(const Verdict& verdict) {
  return fmt::format("{} ({} checked), worst at {:.3g} of the bound",
                     verdict.passed ? "pass" : "FAIL: " + failures_of(verdict), verdict.bound.checked,
                     verdict.bound.worst_bound_ratio);
}

Result<ProbeRunners> open_probe_runners(const std::string& device_filter) {
  // The driver reads its settings when a device opens.
  auto compile = [&] {
    const DriverShaderCachesOff off;
    return ProbeRunner::open(device_filter);
  }();
  if (!compile) return compile.errors();
  auto timed = ProbeRunner::open(device_filter);
  if (!timed) return timed.errors();
  return ProbeRunners{std::move(*compile), std::move(*timed)};
}

std::string driver_cache_line(const ProbeRunners& runners) {
  const DriverShaderCache& compile = runners.compile->driver_shader_cache();
  const DriverShaderCache& timed = runners.timed->driver_shader_cache();
  return fmt::format(
      "Driver's shader cache on disk: {} ({}) on the device where each probe is verified and its pipeline created, "
      "{} ({}) on the device whose dispatches are timed. Driver compile = vkCreate*Pipelines from an empty "
      "VkPipelineCache + the pipeline's first, empty dispatch (where lavapipe generates the machine code), host "
      "steady clock; cold = the first of those stages in the process with the disk cache off",
      name(compile.disk), compile.reason, name(timed.disk), timed.reason);
}

Cell ms_cell(double seconds, int shown) {
  return Cell(fmt::format("{:.{}f}", seconds * 1e3, shown), fmt::format("{:.3f}", seconds * 1e3));
}

std::vector<Column> compile_columns() {
  return {
      {"driver compile ms", "compile_ms", Align::Right}, {"", "create_ms"}, {"", "first_use_ms"}, {"", "compile_cold"}};
}

void add_compile_cells(std::vector<Cell>& cells, const std::optional<PipelineCreation>& creation,
                       const DriverShaderCache& cache) {
  if (!creation) {
    cells.resize(cells.size() + compile_columns().size());
    return;
  }
  const bool was_cold = cold(*creation, cache);
  Cell total = ms_cell(creation->total_seconds());
  if (!was_cold) total.shown += " (not cold)";
  cells.push_back(std::move(total));
  cells.push_back(Cell("", ms_cell(creation->seconds).csv));
  cells.push_back(Cell("", ms_cell(creation->first_use_seconds).csv));
  cells.push_back(Cell("", was_cold ? "true" : "false"));
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one;
  if (!(in >> one)) return "unknown";
  return one;
}

std::string RunRecord::host() const {
  return fmt::format("Host: {} hardware threads; 1-minute load average {} at start, {} at end",
                     std::thread::hardware_concurrency(), load_at_start_, load_average());
}

double RunRecord::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

std::string RunRecord::total() const { return fmt::format("Total run time: {:.1f} s", elapsed_s()); }

void add_csv_option(CLI::App& app, std::string& path) {
  app.add_option("--csv", path, "Also write the table as CSV to this file");
}

void add_device_option(CLI::App& app, std::string& device, const std::string& prefix) {
  app.add_option("--device", device, prefix + "Use the first Vulkan device whose name contains this");
}

int parse_then_run(CLI::App& app, int argc, char** argv, const std::function<int()>& run) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return run();
}

}  // namespace phongc::bench
