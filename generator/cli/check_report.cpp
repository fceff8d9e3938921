#include "cli/check_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <numeric>
#include <set>

namespace phongc::cli {
namespace {

// The length of the UTF-8 sequence at text[i] when it encodes an XML 1.0
// Char, else 0: a stray or truncated byte, an overlong form, a surrogate,
// beyond U+10FFFF, or a code point XML 1.0 excludes.
std::size_t xml_char_length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  std::size_t length = 0;
  char32_t point = 0;
  if (lead < 0x80) {
    length = 1, point = lead;
  } else if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2, point = lead & 0x1F;
  } else if ((lead & 0xF0) == 0xE0) {
    length = 3, point = lead & 0x0F;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4, point = lead & 0x07;
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  for (std::size_t k = 1; k < length; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    point = (point << 6) | (byte(i + k) & 0x3F);
  }
  constexpr char32_t kShortest[] = {0, 0, 0x80, 0x800, 0x10000};  // Below these a form is overlong.
  if (point < kShortest[length] || point > 0x10FFFF) return 0;
  const bool xml_char = point == 0x9 || point == 0xA || point == 0xD || (point >= 0x20 && point <= 0xD7FF) ||
                        (point >= 0xE000 && point <= 0xFFFD) || point >= 0x10000;
  return xml_char ? length : 0;
}

std::string attribute(std::string_view text) { return xml_escaped(text, true); }

std::string seconds(double s) { return fmt::format("{:.3f}", s); }

// Counts as a JUnit testsuite states them.
struct Counts {
  std::size_t tests = 0, failures = 0, errors = 0, skipped = 0;

  Counts& operator+=(const Counts& o) {
    tests += o.tests, failures += o.failures, errors += o.errors, skipped += o.skipped;
    return *this;
  }
};

Counts count(const SceneResult& scene) {
  Counts c;
  for (const auto& check : scene.checks) {
    ++c.tests;
    if (check.skipped) ++c.skipped;
    else if (check.errored()) ++c.errors;
    else if (!check.passed()) ++c.failures;
  }
  return c;
}

Counts count(const CheckRun& run) {
  Counts c;
  for (const auto& scene : run.scenes) c += count(scene);
  return c;
}

// The counts junit-10.xsd allows on <testsuites>: no skipped there.
std::string counted(const Counts& c) {
  return fmt::format("tests=\"{}\" failures=\"{}\" errors=\"{}\"", c.tests, c.failures, c.errors);
}

// A <testsuite>'s: also the skipped.
std::string counted_in_suite(const Counts& c) { return counted(c) + fmt::format(" skipped=\"{}\"", c.skipped); }

double seconds_of(const SceneResult& scene) {
  return std::accumulate(scene.checks.begin(), scene.checks.end(), 0.0,
                         [](double sum, const CheckResult& c) { return sum + c.seconds; });
}

// A scene's classname before junit_classnames makes it unique.
std::string classname_of(const std::string& path) {
  const std::string without_extension = std::filesystem::path(path).replace_extension().string();
  std::string name = "phongc";
  bool after_separator = true;
  for (const char c : without_extension) {
    if (c == '/' || c == '.') {
      after_separator = true;
      continue;
    }
    if (after_separator) name += '.';
    after_separator = false;
    name += c;
  }
  return name;
}

// A failed check's <failure> or <error>: the message is its first
// diagnostic, else its figures; the text, its figures and every diagnostic.
std::string junit_outcome(const CheckResult& check) {
  if (check.skipped) return "        <skipped message=\"not run: the build failed\"/>\n";
  const char* element = check.errored() ? "error" : "failure";
  std::string message, type, text;
  if (check.figures) text += describe(*check.figures) + "\n";
  for (const auto& d : check.diagnostics) text += format(d) + "\n";
  if (!check.diagnostics.empty()) {
    message = format(check.diagnostics.front());
    if (check.diagnostics.size() > 1) message += fmt::format(" (and {} more)", check.diagnostics.size() - 1);
    type = fmt::format(" type=\"{}\"", code(check.diagnostics.front().id));
  } else {
    message = describe(*check.figures);
  }
  return fmt::format("        <{0} message=\"{1}\"{2}>{3}</{0}>\n", element, attribute(message), type,
                     xml_escaped(text, false));
}

std::string junit_testcase(const std::string& classname, const CheckResult& check) {
  std::string out = fmt::format("      <testcase classname=\"{}\" name=\"{}\" time=\"{}\"", attribute(classname),
                                attribute(check.name), seconds(check.seconds));
  return out + (check.passed() ? "/>\n" : ">\n" + junit_outcome(check) + "      </testcase>\n");
}

std::string junit_property(std::string_view name, std::string_view value, std::string_view indent) {
  return fmt::format("{}<property name=\"{}\" value=\"{}\"/>\n", indent, attribute(name), attribute(value));
}

// Each check's pipeline creation, as properties of the scene's suite:
// junit-10.xsd has no <properties> in a <testcase>. Empty when no check
// created one.
std::string junit_pipeline_properties(const SceneResult& scene) {
  std::string properties;
  for (const auto& check : scene.checks) {
    if (!check.pipeline_creation) continue;
    const PipelineFigures& p = *check.pipeline_creation;
    const auto property = [&](std::string_view what, const std::string& value) {
      properties += junit_property(fmt::format("{}.{}", check.name, what), value, "        ");
    };
    property("pipeline_seconds", fmt::format("{}", p.total_seconds()));
    property("pipeline_create_seconds", fmt::format("{}", p.create_seconds));
    property("pipeline_first_use_seconds", fmt::format("{}", p.first_use_seconds));
    property("pipeline_cold", p.cold ? "true" : "false");
  }
  return properties.empty() ? "" : "      <properties>\n" + properties + "      </properties>\n";
}

// A scene's own <testsuite>, which carries its `file`: junit-10.xsd has no
// `file` on a <testcase> (docs/command-line.md).
std::string junit_scene_suite(const SceneResult& scene, const std::string& classname) {
  std::string out = fmt::format("    <testsuite name=\"{0}\" file=\"{0}\" {1} time=\"{2}\">\n", attribute(scene.path),
                                counted_in_suite(count(scene)), seconds(seconds_of(scene)));
  out += junit_pipeline_properties(scene);
  for (const auto& check : scene.checks) out += junit_testcase(classname, check);
  return out + "    </testsuite>\n";
}

nlohmann::ordered_json figures_json(const Figures& f) {
  nlohmann::ordered_json out;
  out[f.tolerance ? "samples" : "pixels"] = f.bound.checked;
  out["max_abs_error"] = f.bound.max_abs_error;
  out["max_rel_error"] = f.bound.max_rel_error;
  if (f.tolerance) out["worst_tolerance_ratio"] = f.tolerance->worst_ratio;
  out["worst_bound_ratio"] = f.bound.worst_bound_ratio;
  if (f.tolerance) out["out_of_tolerance"] = f.tolerance->outside;
  out["out_of_bound"] = f.bound.outside_bound;
  if (f.tolerance) {
    out["not_finite"] = f.tolerance->non_finite;
    out["worst_sample"] = f.tolerance->worst_sample;
  }
  return out;
}

nlohmann::ordered_json check_json(const CheckResult& check) {
  nlohmann::ordered_json out;
  out["name"] = check.name;
  out["status"] = check.skipped ? "skipped" : check.passed() ? "passed" : "failed";
  out["seconds"] = check.seconds;
  out["figures"] = check.figures ? figures_json(*check.figures) : nlohmann::ordered_json(nullptr);
  out["pipeline_creation"] = check.pipeline_creation
                                 ? pipeline_creation_json<nlohmann::ordered_json>(*check.pipeline_creation)
                                 : nlohmann::ordered_json(nullptr);
  // The objects --diagnostics-format json prints, parsed back: one formatter.
  out["diagnostics"] = nlohmann::ordered_json::array();
  for (const auto& d : check.diagnostics) out["diagnostics"].push_back(nlohmann::ordered_json::parse(format_json(d)));
  return out;
}

}  // namespace

std::string describe(const Figures& f) {
  const BoundVerdict& b = f.bound;
  std::string text = fmt::format("{} {}, max abs error {:.3g}, max rel error {:.3g}, worst at ", b.checked,
                                 f.tolerance ? "samples" : "pixels", b.max_abs_error, b.max_rel_error);
  if (f.tolerance) text += fmt::format("{:.3g} of tolerance, ", f.tolerance->worst_ratio);
  text += fmt::format("{:.3g} of bound", b.worst_bound_ratio);
  if (f.passed()) return text;
  if (!f.tolerance) return text + fmt::format(" ({} pixels outside)", b.outside_bound);
  return text + fmt::format(" ({} out of tolerance, {} out of bound, {} not finite, worst sample {})",
                            f.tolerance->outside, b.outside_bound, f.tolerance->non_finite, f.tolerance->worst_sample);
}

bool CheckResult::errored() const {
  return std::any_of(diagnostics.begin(), diagnostics.end(),
                     [](const Diagnostic& d) { return d.kind == DiagnosticKind::Device; });
}

bool SceneResult::passed() const {
  return std::all_of(checks.begin(), checks.end(), [](const CheckResult& c) { return c.passed(); });
}

std::vector<Diagnostic> SceneResult::diagnostics() const {
  std::vector<Diagnostic> all;
  for (const auto& check : checks) all.insert(all.end(), check.diagnostics.begin(), check.diagnostics.end());
  return all;
}

std::string xml_escaped(std::string_view text, bool in_attribute) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t length = xml_char_length(text, i);
    if (length == 0) {
      out += "\xEF\xBF\xBD";  // U+FFFD, for each byte that is not part of a Char.
      ++i;
      continue;
    }
    switch (text[i]) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;  // Also keeps "]]>" out of character data.
      case '&': out += "&amp;"; break;
      case '"': out += in_attribute ? "&quot;" : "\""; break;
      case '\'': out += in_attribute ? "&apos;" : "'"; break;
      case '\r': out += "&#13;"; break;  // A parser turns a literal one into a newline.
      case '\t': out += in_attribute ? "&#9;" : "\t"; break;
      case '\n': out += in_attribute ? "&#10;" : "\n"; break;
      default: out.append(text.substr(i, length));
    }
    i += length;
  }
  return out;
}

std::string local_iso8601(std::time_t when) {
  std::tm local{};
  localtime_r(&when, &local);
  char date_time[20], offset[6];
  std::strftime(date_time, sizeof date_time, "%Y-%m-%dT%H:%M:%S", &local);
  std::strftime(offset, sizeof offset, "%z", &local);
  // %z is +hhmm; the extended form, as the date and time are, is +hh:mm.
  const std::string_view zone = offset;
  return fmt::format("{}{}:{}", date_time, zone.substr(0, 3), zone.substr(3));
}

std::vector<std::string> junit_classnames(const std::vector<SceneResult>& scenes) {
  std::vector<std::string> names;
  std::set<std::string> taken;  // As the XML holds them: two paths may differ only in bytes it replaces.
  for (const auto& scene : scenes) {
    const std::string base = classname_of(scene.path);
    std::string name = base;
    for (int n = 2; taken.count(attribute(name)) != 0; ++n) name = fmt::format("{}_{}", base, n);
    taken.insert(attribute(name));
    names.push_back(std::move(name));
  }
  return names;
}

// One suite for the run, holding its properties, and in it one per scene:
// the layout PHPUnit writes, which Jenkins, GitLab and GitHub's reporters read.
std::string junit_report(const CheckRun& run) {
  const Counts c = count(run);
  const std::string time = fmt::format("time=\"{}\"", seconds(run.seconds));
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += fmt::format("<testsuites name=\"phongc check\" {} {}>\n", counted(c), time);
  out += fmt::format("  <testsuite name=\"phongc check\" {} {} timestamp=\"{}\">\n", counted_in_suite(c), time,
                     attribute(run.started));
  out += "    <properties>\n";
  auto property = [&](std::string_view name, std::string_view value) { out += junit_property(name, value, "      "); };
  property("phongc", run.phongc_version);
  property("device", run.device);
  property("validation", run.validation ? "true" : "false");
  property("driver_shader_cache", run.driver_shader_cache.disk);
  property("driver_shader_cache_reason", run.driver_shader_cache.reason);
  for (const auto& [name, value] : run.options.items())
    property(name, value.is_string() ? value.get<std::string>() : value.dump());
  out += "    </properties>\n";
  const std::vector<std::string> classnames = junit_classnames(run.scenes);
  for (std::size_t i = 0; i < run.scenes.size(); ++i) out += junit_scene_suite(run.scenes[i], classnames[i]);
  out += "  </testsuite>\n</testsuites>\n";
  return out;
}

std::string json_report(const CheckRun& run) {
  nlohmann::ordered_json out;
  out["format_version"] = kReportFormatVersion;
  out["phongc"] = run.phongc_version;
  out["device"] = run.device;
  out["validation"] = run.validation;
  out["driver_shader_cache"] = driver_shader_cache_json<nlohmann::ordered_json>(run.driver_shader_cache);
  out["options"] = run.options;
  out["started"] = run.started;
  out["seconds"] = run.seconds;
  const auto passed =
      std::count_if(run.scenes.begin(), run.scenes.end(), [](const SceneResult& s) { return s.passed(); });
  out["passed"] = passed;
  out["failed"] = static_cast<std::ptrdiff_t>(run.scenes.size()) - passed;
  out["scenes"] = nlohmann::ordered_json::array();
  for (const auto& scene : run.scenes) {
    nlohmann::ordered_json s;
    s["path"] = scene.path;
    s["passed"] = scene.passed();
    s["checks"] = nlohmann::ordered_json::array();
    for (const auto& check : scene.checks) s["checks"].push_back(check_json(check));
    out["scenes"].push_back(std::move(s));
  }
  // Paths may hold bytes that are not UTF-8: replaced, as format_json does.
  // Numbers are the shortest text that reads back as the same double; an
  // infinite ratio (an error where the bound allows none) is null.
  return out.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace phongc::cli
