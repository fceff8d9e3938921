#include "heatmap_layout.h"

#include <algorithm>
#include <cmath>

#include "image/text.h"

namespace phongc::image {
namespace {

// A title of two lines keeps to a tenth of the picture's height at any
// size; only at the smallest font may it take four.
constexpr std::size_t kMaxTitleLines = 2;
constexpr std::size_t kMaxSmallTitleLines = 4;

// One font pixel per 128 pixels of the picture's smaller side, 1 to 8: text
// keeps its share of the picture as it grows.
int font_scale(int width, int height) { return std::clamp(std::min(width, height) / 128, 1, 8); }

// The legend's columns, left to right, in multiples of the font scale: a gap
// (where the worst pixel's arrow points at the bar), the bar, the ticks, a
// gap, the labels, a margin.
struct Columns {
  int gap, bar, tick, label_gap, margin;
};
// The gap after the ticks keeps a major tick from reading as a minus sign.
Columns columns(int s) { return {3 * s, 5 * s, 2 * s, 2 * s, 3 * s}; }

int widest_label(DiffScale scale, int s) {
  int widest = text_width(kBeyondLabel, s);
  for (const Tick& tick : ticks(scale)) widest = std::max(widest, text_width(tick.label, s));
  return widest;
}

// The labels of the ticks beside `bar` (in image rows), as many as fit
// without touching: both ends first, then the others bottom up.
std::vector<PlacedLabel> placed_labels(DiffScale scale, const Box& bar, int s) {
  const int height = kGlyphRows * s;
  std::vector<PlacedLabel> candidates;
  for (const Tick& tick : ticks(scale))
    if (!tick.label.empty()) candidates.push_back({bar_row(bar, tick.position) - height / 2, tick.label});
  std::vector<PlacedLabel> placed;
  const auto fits = [&](const PlacedLabel& label) {
    return std::all_of(placed.begin(), placed.end(),
                       [&](const PlacedLabel& p) { return std::abs(p.top - label.top) >= height + s; });
  };
  std::vector<std::size_t> order;
  if (!candidates.empty()) order.push_back(0);
  if (candidates.size() > 1) order.push_back(candidates.size() - 1);
  for (std::size_t i = 1; i + 1 < candidates.size(); ++i) order.push_back(i);
  for (const std::size_t i : order)
    if (fits(candidates[i])) placed.push_back(candidates[i]);
  return placed;
}

// The title's lines at the largest font scale up to `s` at which each line
// fits `width` and there are at most kMaxTitleLines (at scale 1,
// kMaxSmallTitleLines). Failing that, at scale 1, each line cut with "..."
// where it does not fit, and the rendered part's lines after its first
// dropped until there are kMaxSmallTitleLines: the plotted part says what
// the picture shows. No title at all where even a few letters would not fit.
std::vector<std::string> title_lines(const std::vector<std::string>& rendered, const std::vector<std::string>& plotted,
                                     int width, int s, int& title_scale) {
  const auto fits = [width](const std::vector<std::string>& lines, int scale) {
    return lines.size() <= (scale == 1 ? kMaxSmallTitleLines : kMaxTitleLines) &&
           std::all_of(lines.begin(), lines.end(), [&](const std::string& l) { return text_width(l, scale) <= width; });
  };
  for (title_scale = s; title_scale >= 1; --title_scale) {
    std::vector<std::string> lines = wrapped(rendered, width, title_scale);
    for (std::string& line : wrapped(plotted, width, title_scale)) lines.push_back(std::move(line));
    if (fits(lines, title_scale)) return lines;
  }
  title_scale = 1;
  if (width < text_width("phongc...", 1)) return {};
  std::vector<std::string> first = wrapped(rendered, width, 1), second = wrapped(plotted, width, 1);
  const std::size_t most = kMaxSmallTitleLines;
  const std::size_t kept = first.empty() ? 0 : std::max<std::size_t>(1, most - std::min(second.size(), most));
  first.resize(std::min(first.size(), kept));
  first.insert(first.end(), second.begin(), second.end());
  first.resize(std::min(first.size(), most));
  for (std::string& line : first) line = elided(line, width, 1);
  return first;
}

}  // namespace

int bar_row(const Box& bar, double position) {
  const int rows = bar.bottom - bar.top;
  return bar.bottom - 1 - static_cast<int>(std::lround(position * std::max(0, rows - 1)));
}

HeatmapLayout heatmap_layout(std::uint32_t width, std::uint32_t height, DiffScale scale,
                             const std::vector<std::string>& rendered, const std::vector<std::string>& plotted) {
  HeatmapLayout l;
  const int w = static_cast<int>(width), h = static_cast<int>(height);
  const int s = l.scale = font_scale(w, h);
  const Columns c = columns(s);
  // Rows of the legend, from the top of the picture: room for half the top
  // label above the bar; the swatch and its label at the bottom, with room
  // for half the bottom label between.
  const int half_label = (kGlyphRows * s + 1) / 2;
  const int swatch_bottom = h - 2 * s, swatch_top = swatch_bottom - kGlyphRows * s;
  const int bar_top = half_label + s, bar_bottom = swatch_top - 2 * s - half_label;
  l.labelled = bar_bottom - bar_top >= 16 * s;
  const int legend_width =
      l.labelled ? c.gap + c.bar + c.tick + c.label_gap + widest_label(scale, s) + c.margin : c.gap + c.bar + 2 * s;
  const int total_width = w + legend_width;

  const int margin = 3;  // Title margins, in its own font pixels.
  const std::vector<std::string> lines = title_lines(rendered, plotted, total_width - 2 * margin * s, s, l.title_scale);
  const int ts = l.title_scale, pitch = (kLineRows + 2) * ts;
  const int title_height = lines.empty() ? 0 : 2 * margin * ts + static_cast<int>(lines.size()) * pitch - 2 * ts;
  l.title_left = margin * ts;
  for (std::size_t i = 0; i < lines.size(); ++i)
    l.title.push_back({margin * ts + static_cast<int>(i) * pitch, lines[i]});

  l.size = {0, 0, total_width, title_height + h};
  l.picture = {0, title_height, w, title_height + h};
  const int bar_left = w + c.gap, bar_right = bar_left + c.bar;
  if (l.labelled) {
    l.bar = {bar_left, title_height + bar_top, bar_right, title_height + bar_bottom};
    l.swatch = {bar_left, title_height + swatch_top, bar_right, title_height + swatch_bottom};
    l.major_tick = c.tick;
    l.minor_tick = std::max(1, c.tick / 2);
    l.label_left = bar_right + c.tick + c.label_gap;
    l.labels = placed_labels(scale, l.bar, s);
  } else {
    const int edge = h > 2 * s ? s : 0;
    l.bar = {bar_left, title_height + edge, bar_right, title_height + h - edge};
  }
  return l;
}

}  // namespace phongc::image
