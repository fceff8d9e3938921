#include "image/diff_scale.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace phongc::image {
namespace {

// Each scale's axis: log10 of the value from `low` to `high` (decades), or
// the value itself from `low` to `high`.
struct Axis {
  DiffScale scale;
  std::string_view name;
  std::string_view plotted;
  std::string_view unit;  // After a value in the title.
  bool log;
  int low, high;
};
constexpr std::array<Axis, 3> kAxes{{
    {DiffScale::BoundLog, "bound-log", "error / bound, log scale", "of bound", true, -4, 0},
    {DiffScale::BoundLinear, "bound-linear", "error / bound, linear", "of bound", false, 0, 1},
    {DiffScale::Lsb8Log, "lsb8", "error in 8-bit sRGB codes, log scale", "codes", true, -6, 0},
}};

const Axis& axis(DiffScale scale) {
  return *std::find_if(kAxes.begin(), kAxes.end(), [scale](const Axis& a) { return a.scale == scale; });
}

// A decade's label as people write it: 0.01 to 10 in decimals, smaller ones as 1e-3.
std::string decade_label(int decade) {
  if (decade >= 0) return fmt::format("{}", static_cast<long long>(std::llround(std::pow(10.0, decade))));
  if (decade >= -2) return fmt::format("0.{}1", std::string(static_cast<std::size_t>(-decade - 1), '0'));
  return fmt::format("1e{}", decade);
}

}  // namespace

std::string_view name(DiffScale scale) { return axis(scale).name; }

std::optional<DiffScale> diff_scale_named(std::string_view name) {
  for (const Axis& a : kAxes)
    if (a.name == name) return a.scale;
  return std::nullopt;
}

std::vector<std::string> diff_scale_names() {
  std::vector<std::string> names;
  for (const Axis& a : kAxes) names.emplace_back(a.name);
  return names;
}

std::string diff_scales_described() {
  std::string out;
  for (std::size_t i = 0; i < kAxes.size(); ++i) {
    const Axis& a = kAxes[i];
    const auto end = [&a](int at) { return a.log ? decade_label(at) : fmt::format("{}", at); };
    out += fmt::format("{}{} ({} from {} to {})",
                       i == 0                  ? ""
                       : i + 1 == kAxes.size() ? " or "
                                               : ", ",
                       a.name, a.plotted, end(a.low), end(a.high));
  }
  return out;
}

std::string_view plotted(DiffScale scale) { return axis(scale).plotted; }

std::string value_text(DiffScale scale, double value) { return fmt::format("{:.2g} {}", value, axis(scale).unit); }

double bar_position(DiffScale scale, double value) {
  const Axis& a = axis(scale);
  if (!(value > (a.log ? 0.0 : a.low))) return 0;
  const double v = a.log ? std::log10(value) : value;
  return std::clamp((v - a.low) / (a.high - a.low), 0.0, 1.0);
}

std::vector<Tick> ticks(DiffScale scale) {
  const Axis& a = axis(scale);
  std::vector<Tick> out;
  const double span = a.high - a.low;
  if (!a.log) {
    for (int quarter = 0; quarter <= 4; ++quarter) {
      const double value = a.low + span * quarter / 4;
      out.push_back({quarter / 4.0, fmt::format("{}", value)});
    }
    return out;
  }
  for (int decade = a.low; decade <= a.high; ++decade) {
    out.push_back({(decade - a.low) / span, decade_label(decade)});
    if (decade == a.high) break;
    for (int k = 2; k <= 9; ++k) out.push_back({(decade + std::log10(k) - a.low) / span, ""});
  }
  return out;
}

}  // namespace phongc::image
