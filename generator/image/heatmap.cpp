#include "image/heatmap.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "common/limits.h"
#include "heatmap_layout.h"
#include "image/text.h"

namespace phongc::image {
namespace {

constexpr std::array<std::array<std::uint8_t, 3>, 9> kViridis{{
    {68, 1, 84},
    {71, 44, 122},
    {59, 81, 139},
    {44, 113, 142},
    {33, 144, 141},
    {39, 173, 129},
    {92, 200, 99},
    {170, 220, 50},
    {253, 231, 37},
}};
constexpr std::array<std::uint8_t, 3> kText{240, 240, 240};
constexpr std::array<std::uint8_t, 3> kWhite{255, 255, 255};
constexpr std::array<std::uint8_t, 3> kBlack{0, 0, 0};

struct Worst {
  std::uint32_t x = 0, y = 0;
  HeatmapPixel pixel;
};

// The largest value, NaN above all, the first in row order among equals.
std::optional<Worst> worst_pixel(const HeatmapRequest& r) {
  std::optional<Worst> worst;
  const auto key = [](double v) { return std::isnan(v) ? HUGE_VAL : v; };
  for (std::uint32_t y = 0; y < r.height; ++y) {
    for (std::uint32_t x = 0; x < r.width; ++x) {
      const auto& p = r.pixels[std::size_t{y} * r.width + x];
      if (p && (!worst || key(p->value) > key(worst->pixel.value))) worst = Worst{x, y, *p};
    }
  }
  return worst;
}

std::size_t beyond_bound(const HeatmapRequest& r) {
  return static_cast<std::size_t>(
      std::count_if(r.pixels.begin(), r.pixels.end(), [](const auto& p) { return p && p->outside_bound; }));
}

// The title's second part: what is plotted, the worst pixel, the failures.
std::vector<std::string> plotted_phrases(const HeatmapRequest& r, const std::optional<Worst>& worst,
                                         std::size_t beyond) {
  std::vector<std::string> phrases{std::string(plotted(r.scale))};
  if (worst) {
    phrases.push_back(fmt::format("worst {}", value_text(r.scale, worst->pixel.value)));
    phrases.push_back(fmt::format("at ({}, {})", worst->x, worst->y));
  } else {
    phrases.emplace_back("no pixel covered");
  }
  if (beyond > 0)
    phrases.push_back(
        fmt::format("{} pixel{} beyond {} bound", beyond, beyond == 1 ? "" : "s", beyond == 1 ? "its" : "their"));
  return phrases;
}

std::array<std::uint8_t, 3> colour_of(DiffScale scale, const HeatmapPixel& p) {
  return p.outside_bound ? kBeyondBound : viridis(bar_position(scale, p.value));
}

void fill(Rgba8& image, const Box& box, std::array<std::uint8_t, 3> rgb) {
  for (int y = box.top; y < box.bottom; ++y)
    for (int x = box.left; x < box.right; ++x) image.set(x, y, rgb);
}

// A ring around the worst pixel, white between black edges so that it shows
// on every colour of the scale, clipped to the picture.
void ring(Rgba8& image, const Box& picture, int x, int y, int scale) {
  const double outer = 3 * scale + 2, inner = outer - scale;
  const int reach = static_cast<int>(outer) + 1;
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const int px = picture.left + x + dx, py = picture.top + y + dy;
      if (!picture.contains(px, py)) continue;
      const double d = std::hypot(dx, dy);
      if (d >= inner && d < outer) image.set(px, py, kWhite);
      else if ((d >= inner - 1 && d < inner) || (d >= outer && d < outer + 1)) image.set(px, py, kBlack);
    }
  }
}

// An arrow left of the bar, its tip at (tip_x, y), pointing right.
void arrow(Rgba8& image, int tip_x, int y, int scale) {
  const int half = 2 * scale;
  for (int d = -half; d <= half; ++d)
    for (int x = tip_x - 2 * scale + std::abs(d); x <= tip_x; ++x) image.set(x, y + d, kText);
}

void draw_legend(Rgba8& image, const HeatmapLayout& l, DiffScale scale, const std::optional<Worst>& worst) {
  const Box& bar = l.bar;
  const int rows = bar.bottom - bar.top;
  for (int y = bar.top; y < bar.bottom; ++y) {
    const double t = rows > 1 ? static_cast<double>(bar.bottom - 1 - y) / (rows - 1) : 0;
    fill(image, {bar.left, y, bar.right, y + 1}, viridis(t));
  }
  const auto row_of = [&bar](double position) { return bar_row(bar, position); };
  if (l.labelled) {
    const int s = l.scale, thickness = std::max(1, s / 2);
    // Minor ticks only where each stands apart from its neighbours.
    const std::vector<Tick> all = ticks(scale);
    std::vector<int> rows_of_ticks;
    for (const Tick& tick : all) rows_of_ticks.push_back(row_of(tick.position));
    std::sort(rows_of_ticks.begin(), rows_of_ticks.end());
    bool minor_apart = true;
    for (std::size_t i = 1; i < rows_of_ticks.size(); ++i)
      minor_apart = minor_apart && rows_of_ticks[i] - rows_of_ticks[i - 1] >= 2 * thickness;
    for (const Tick& tick : all) {
      if (tick.label.empty() && !minor_apart) continue;
      const int y = row_of(tick.position) - (thickness - 1) / 2;
      const int length = tick.label.empty() ? l.minor_tick : l.major_tick;
      fill(image, {bar.right, y, bar.right + length, y + thickness}, kText);
    }
    for (const PlacedLabel& label : l.labels) draw_text(image, l.label_left, label.top, label.text, kText, s);
    fill(image, l.swatch, kBeyondBound);
    draw_text(image, l.label_left, l.swatch.top, kBeyondLabel, kText, s);
  }
  if (!worst || rows < 1) return;
  if (worst->pixel.outside_bound) {
    if (l.labelled) arrow(image, bar.left - 1, (l.swatch.top + l.swatch.bottom) / 2, l.scale);
  } else {
    arrow(image, bar.left - 1, row_of(bar_position(scale, worst->pixel.value)), l.scale);
  }
}

}  // namespace

std::array<std::uint8_t, 3> viridis(double t) {
  if (!(t > 0)) return kViridis.front();
  if (t >= 1) return kViridis.back();
  const double at = t * (kViridis.size() - 1);
  const auto i = static_cast<std::size_t>(at);
  const double f = at - static_cast<double>(i);
  std::array<std::uint8_t, 3> out{};
  for (int c = 0; c < 3; ++c)
    out[c] = static_cast<std::uint8_t>(std::lround(kViridis[i][c] + (kViridis[i + 1][c] - kViridis[i][c]) * f));
  return out;
}

Result<Rgba8> error_heatmap(const HeatmapRequest& r) {
  if (r.width == 0 || r.height == 0 || r.width > kMaxRenderSide || r.height > kMaxRenderSide)
    return make<diag::Misuse>(
        fmt::format("a heatmap of {}x{} pixels; allowed: 1 to {} a side", r.width, r.height, kMaxRenderSide));
  if (r.pixels.size() != std::size_t{r.width} * r.height)
    return make<diag::Misuse>(fmt::format("a {}x{} heatmap given {} pixels", r.width, r.height, r.pixels.size()));
  const std::optional<Worst> worst = worst_pixel(r);
  const std::vector<std::string> plotted = plotted_phrases(r, worst, beyond_bound(r));
  const HeatmapLayout l = heatmap_layout(r.width, r.height, r.scale, r.title, plotted);
  Rgba8 image(static_cast<std::uint32_t>(l.size.right), static_cast<std::uint32_t>(l.size.bottom));
  fill(image, l.size, kPanel);
  for (std::uint32_t y = 0; y < r.height; ++y) {
    for (std::uint32_t x = 0; x < r.width; ++x) {
      const auto& p = r.pixels[std::size_t{y} * r.width + x];
      image.set(l.picture.left + static_cast<int>(x), l.picture.top + static_cast<int>(y),
                p ? colour_of(r.scale, *p) : kUncovered);
    }
  }
  if (worst) ring(image, l.picture, static_cast<int>(worst->x), static_cast<int>(worst->y), l.scale);
  draw_legend(image, l, r.scale, worst);
  for (const PlacedLabel& line : l.title) draw_text(image, l.title_left, line.top, line.text, kText, l.title_scale);
  return image;
}

}  // namespace phongc::image
