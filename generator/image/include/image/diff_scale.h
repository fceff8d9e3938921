#pragma once
// What the heatmap plots (`phongc render --diff-scale`): each pixel's value
// and where it lies on the colour bar, with the bar's ticks. The log scales'
// decades are fixed, not fitted to the picture, so two heatmaps of one scale
// compare at a glance.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace phongc::image {

enum class DiffScale {
  // error / bound (the largest over the channels), log10 from 1e-4 to 1:
  // how much of its bound each pixel uses; below 1e-4 (0 included) the
  // bottom colour.
  BoundLog,
  // error / bound, linear from 0 to 1.
  BoundLinear,
  // The error on an 8-bit sRGB display in codes (rgba8.h
  // display_error_lsb8), log10 from 1e-6 to 1: whether anyone could see
  // it. From 1 code up the top colour.
  Lsb8Log,
};
inline constexpr DiffScale kDefaultDiffScale = DiffScale::BoundLog;

// Its --diff-scale name: "bound-log", "bound-linear", "lsb8".
std::string_view name(DiffScale scale);
std::optional<DiffScale> diff_scale_named(std::string_view name);
// Every name, in the order of the enum (for the command line's choices).
std::vector<std::string> diff_scale_names();

// Every scale for --help: "bound-log (error / bound, log scale from 1e-4 to
// 1), bound (...) or lsb8 (...)".
std::string diff_scales_described();

// What is plotted, for the heatmap's title: "error / bound, log scale".
std::string_view plotted(DiffScale scale);
// `value` as the title gives it: "0.061 of bound", "0.0021 codes".
std::string value_text(DiffScale scale, double value);

// Where `value` lies on the colour bar: 0 at the bottom to 1 at the top,
// clamped; NaN at the bottom (a NaN pixel is outside its bound, so shown
// apart anyway).
double bar_position(DiffScale scale, double value);

// A tick on the colour bar: major ones labelled ("1e-4", "0.01", "1"),
// minor ones (2..9 within each decade of a log scale) not.
struct Tick {
  double position = 0;  // As bar_position.
  std::string label;    // Empty for a minor tick.
};
std::vector<Tick> ticks(DiffScale scale);

}  // namespace phongc::image
