#pragma once
// What every benchmark reports with: the table printed on stdout and the
// same rows as CSV, the timing statistics (warm-up, interleaved rounds,
// median and spread), the verdict of the check a timed shader passed, the
// host's state around the run, and the command-line options they share.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstddef>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "pipeline/pipeline.h"
#include "pipeline/render_check.h"
#include "run/timing.h"

namespace phongc::bench {

// ---------------------------------------------------------------------------
// Tables: one set of rows, printed as markdown and written as CSV.

// A CSV field, quoted where it must be.
std::string csv_field(const std::string& s);

enum class Align { Left, Right };

// A column: its heading in the printed table and its name in the CSV; an
// empty one leaves the column out of that output (the CSV carries more
// digits and columns a reader of the table does not need).
struct Column {
  std::string heading;
  std::string csv_name;
  Align align = Align::Left;
};

// A cell: what the table shows and what the CSV holds, the same text unless
// given apart.
struct Cell {
  Cell() = default;
  Cell(std::string both) : shown(both), csv(std::move(both)) {}  // NOLINT: a string is a cell.
  Cell(const char* both) : Cell(std::string(both)) {}            // NOLINT
  Cell(std::string shown_text, std::string csv_text) : shown(std::move(shown_text)), csv(std::move(csv_text)) {}
  std::string shown, csv;
};

class Table {
 public:
  explicit Table(std::vector<Column> columns) : columns_(std::move(columns)) {}
  // Fewer cells than columns: the rest are empty (a failed row's).
  void add(std::vector<Cell> row) { rows_.push_back(std::move(row)); }
  std::string markdown() const;
  std::string csv() const;

 private:
  std::vector<Column> columns_;
  std::vector<std::vector<Cell>> rows_;
};

struct Spread;  // Below, with the timing.

// Cells every timing row has, appended to `cells`:
// a failed row's reason in the next cell, shown only, and `columns` cells in all.
void add_failure_cells(std::vector<Cell>& cells, const std::string& failure, std::size_t columns);
// The median, min and max of `seconds` times `unit` (1e3: ms), to `shown` and `csv` decimal places.
void add_spread_cells(std::vector<Cell>& cells, const Spread& seconds, double unit, int shown, int csv);
// A speed-up: "2.31x" shown, 4 decimals in the CSV; "n/a" and empty without one.
Cell ratio_cell(std::optional<double> ratio);
// CSV only: "ok", or "failed: " and why.
Cell status_cell(const std::optional<std::string>& failure);

// Writes `text` to `path`; on failure says so on stderr, as `program`.
bool write_file(const std::string& path, const std::string& text, std::string_view program);

// ---------------------------------------------------------------------------
// Timing.

double median(std::vector<double> v);

struct Spread {
  double median = 0, min = 0, max = 0;
};
Spread spread_of(const std::vector<double>& seconds);  // Of at least one value.

// Untimed work for `duration` (or until `dispatch` fails): the first
// dispatches after a device opens run up to 1.6x slower (buffers first
// touched, a CPU driver's thread pool and clocks ramping up), measured by
// bench_variants as a slow first third of the first variant's repetitions.
void warm_up(std::chrono::milliseconds duration, const std::function<bool()>& dispatch);

// One thing timed over rounds: a time per round, or why it stopped.
struct Timed {
  std::vector<double> seconds;
  std::optional<std::string> failure;  // Set before the rounds: not timed at all.
  Spread spread() const { return spread_of(seconds); }
  bool timed() const { return !failure && !seconds.empty(); }
};

// A round's time of one entry, or why it could not be taken.
using Measurement = std::variant<double, std::string>;

// `rounds` rounds, each measuring every entry not failed in turn, so drift in
// the machine's speed (another process on a shared CPU driver's cores)
// touches them alike. A failed measurement fails its entry, which is not
// measured again.
void time_interleaved(const std::vector<Timed*>& entries, int rounds,
                      const std::function<Measurement(std::size_t entry, int round)>& measure);

// The clocks the timings came from (a device's timestamps, or the host's).
class Clocks {
 public:
  void add(const std::string& clock) { clocks_.insert(clock); }
  std::string text() const;  // "none (nothing timed)" when empty.

 private:
  std::set<std::string> clocks_;
};

// ---------------------------------------------------------------------------
// The check a timed shader passed: the oracle and the propagated bound, as
// `phongc check` judges them.

struct Verdict {
  bool passed = false;
  BoundVerdict bound;              // The verification's, as the stage judged it.
  std::size_t over_tolerance = 0;  // The probe's samples beyond the stated tolerance (a render has none).
};
Verdict verdict_of(const Verification& v);
Verdict verdict_of(const RenderVerification& r);
// "pass" or "FAIL: 3/640 outside the bound", and the worst fraction of the
// bound, as two cells under verdict_columns().
std::vector<Column> verdict_columns();
std::vector<Cell> verdict_cells(const Verdict& verdict);
// verdict_cells appended to `cells`, or two empty ones where no check ran.
void add_verdict_cells(std::vector<Cell>& cells, const std::optional<Verdict>& verdict);
std::string describe(const Verdict& verdict);  // One line for stderr.

// ---------------------------------------------------------------------------
// The driver's compile of a pipeline (run/timing.h PipelineCreation) and its
// shader cache, stated beside phongc's build.

// A benchmark that times dispatches opens two devices on the same physical
// device: `compile`, with the driver's disk cache turned off
// (turn_driver_shader_caches_off), where verify() runs each probe, so that its
// pipeline creation is a cold compile; and `timed`, with the cache as the
// environment sets it, whose dispatches are timed as an application's would
// be. They differ where the driver compiles at dispatches too: lavapipe
// inlines the values a shader's loops read from a uniform block and compiles
// the shader again at every dispatch (unless that inlining removed less than
// half of it), and with its disk cache on each of those is a lookup.
struct ProbeRunners {
  std::unique_ptr<ProbeRunner> compile;
  std::unique_ptr<ProbeRunner> timed;
};
// Both open, or why not. Call it before any other device opens.
Result<ProbeRunners> open_probe_runners(const std::string& device_filter);
// For a report's header: both devices' disk caches and what the compile
// columns mean.
std::string driver_cache_line(const ProbeRunners& runners);

// The build's time, shown in ms to `shown` decimals, the CSV to 3.
Cell ms_cell(double seconds, int shown = 1);
// The columns of a pipeline's compile: shown, the driver's compile in all
// (creation + first use), marked "(not cold)" where it was not cold(); in
// the CSV also its parts and whether it was cold. add_compile_cells fills
// them (empty where nothing was created).
std::vector<Column> compile_columns();
void add_compile_cells(std::vector<Cell>& cells, const std::optional<PipelineCreation>& creation,
                       const DriverShaderCache& cache);

// The seconds `f` takes on the steady clock, and what it returned.
template <class F>
auto time_of(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  auto result = std::forward<F>(f)();
  return std::pair{std::move(result), std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
}

// ---------------------------------------------------------------------------
// The run: how loaded the host was and how long it took.

// The 1-minute load average, where the system says (Linux); timings on a
// shared CPU driver are only as quiet as the machine.
std::string load_average();

class RunRecord {
 public:
  RunRecord() : started_(std::chrono::steady_clock::now()), load_at_start_(load_average()) {}
  // "Host: N hardware threads; 1-minute load average A at start, B at end".
  std::string host() const;
  double elapsed_s() const;
  std::string total() const;  // "Total run time: 12.3 s".

 private:
  std::chrono::steady_clock::time_point started_;
  std::string load_at_start_;
};

// ---------------------------------------------------------------------------
// Command-line options the benchmarks share.

void add_csv_option(CLI::App& app, std::string& path);
void add_device_option(CLI::App& app, std::string& device, const std::string& prefix = "");
// `--name` with a value in [lo, hi], its default shown in --help.
template <class T>
CLI::Option* add_bounded(CLI::App& app, const std::string& name, T& value, T lo, T hi, const std::string& help) {
  return app.add_option(name, value, help)->check(CLI::Range(lo, hi))->capture_default_str();
}
// Parses the command line, then returns run()'s status (CLI11's on a parse error or --help).
int parse_then_run(CLI::App& app, int argc, char** argv, const std::function<int()>& run);
// A benchmark's main(): `add_options` declares its options, `run` runs it.
template <class Options>
int bench_main(int argc, char** argv, const std::string& description, void (*add_options)(CLI::App&, Options&),
               int (*run)(const Options&)) {
  Options options;
  CLI::App app{description};
  add_options(app, options);
  return parse_then_run(app, argc, argv, [&] { return run(options); });
}

}  // namespace phongc::bench
