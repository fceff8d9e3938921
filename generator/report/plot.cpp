#include "report/plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string_view>

#include "image/font.h"
#include "image/png.h"

namespace phongc::report {

namespace font = image::font;

std::vector<std::pair<std::size_t, std::size_t>> pareto_front(const ScatterPlot& plot) {
  struct Candidate {
    double x, y;
    std::size_t series, point;
  };
  std::vector<Candidate> all;
  for (std::size_t s = 0; s < plot.series.size(); ++s) {
    const auto& points = plot.series[s].points;
    for (std::size_t p = 0; p < points.size(); ++p)
      if (std::isfinite(points[p].x) && std::isfinite(points[p].y)) all.push_back({points[p].x, points[p].y, s, p});
  }
  std::sort(all.begin(), all.end(), [](const Candidate& a, const Candidate& b) {
    if (a.x != b.x) return a.x < b.x;
    if (a.y != b.y) return a.y < b.y;
    if (a.series != b.series) return a.series < b.series;
    return a.point < b.point;
  });
  // Sweep by increasing x. Within one x only the lowest y can be optimal, and
  // it is unless a point of smaller x has a y as low or lower.
  std::vector<std::pair<std::size_t, std::size_t>> front;
  double best_y = std::numeric_limits<double>::infinity();  // Lowest y among smaller x.
  for (std::size_t i = 0; i < all.size();) {
    std::size_t end = i;
    while (end < all.size() && all[end].x == all[i].x) ++end;
    const double group_min = all[i].y;
    if (group_min < best_y)
      for (std::size_t j = i; j < end && all[j].y == group_min; ++j) front.emplace_back(all[j].series, all[j].point);
    best_y = std::min(best_y, group_min);
    i = end;
  }
  return front;
}

namespace {

// ---------------------------------------------------------------- canvas

struct Color {
  std::uint8_t r, g, b;
};

constexpr Color kWhite{255, 255, 255};
constexpr Color kText{30, 30, 30};
constexpr Color kFrame{70, 70, 70};
constexpr Color kGrid{226, 226, 226};
constexpr Color kFront{35, 35, 35};
constexpr Color kLegendEdge{190, 190, 190};
constexpr Color kClamped{110, 110, 110};

// Okabe & Ito's colour-blind-safe palette (yellow, too pale on white, left
// out), then two darker extras.
constexpr std::array<Color, 8> kPalette = {{
    {0, 114, 178},    // blue
    {213, 94, 0},     // vermillion
    {0, 158, 115},    // bluish green
    {204, 121, 167},  // reddish purple
    {230, 159, 0},    // orange
    {86, 180, 233},   // sky blue
    {90, 90, 90},     // dark grey
    {140, 86, 75},    // brown
}};

Color darker(Color c) {
  return {static_cast<std::uint8_t>(c.r * 0.6), static_cast<std::uint8_t>(c.g * 0.6),
          static_cast<std::uint8_t>(c.b * 0.6)};
}

struct Box {
  int x0, y0, x1, y1;  // Inclusive.
  bool intersects(const Box& o) const { return x0 <= o.x1 && o.x0 <= x1 && y0 <= o.y1 && o.y0 <= y1; }
  bool inside(const Box& o) const { return x0 >= o.x0 && x1 <= o.x1 && y0 >= o.y0 && y1 <= o.y1; }
};

class Canvas {
 public:
  Canvas(int width, int height)
      : width_(width), height_(height), rgb_(static_cast<std::size_t>(width) * height * 3, 255) {}

  int width() const { return width_; }
  int height() const { return height_; }
  std::uint8_t* row(int y) { return rgb_.data() + static_cast<std::size_t>(y) * width_ * 3; }
  const std::vector<std::uint8_t>& pixels() const { return rgb_; }

  // Mixes `c` into pixel (x, y) with opacity `alpha` (0..1); outside is ignored.
  void blend(int x, int y, Color c, double alpha = 1.0) {
    if (x < 0 || y < 0 || x >= width_ || y >= height_ || alpha <= 0) return;
    std::uint8_t* p = rgb_.data() + (static_cast<std::size_t>(y) * width_ + x) * 3;
    if (alpha >= 1) {
      p[0] = c.r, p[1] = c.g, p[2] = c.b;
      return;
    }
    auto mix = [alpha](std::uint8_t from, std::uint8_t to) {
      return static_cast<std::uint8_t>(std::lround(from + (to - from) * alpha));
    };
    p[0] = mix(p[0], c.r), p[1] = mix(p[1], c.g), p[2] = mix(p[2], c.b);
  }

  void fill(const Box& b, Color c) {
    for (int y = b.y0; y <= b.y1; ++y)
      for (int x = b.x0; x <= b.x1; ++x) blend(x, y, c);
  }

  void outline(const Box& b, Color c) {
    line(b.x0, b.y0, b.x1, b.y0, c);
    line(b.x1, b.y0, b.x1, b.y1, c);
    line(b.x1, b.y1, b.x0, b.y1, c);
    line(b.x0, b.y1, b.x0, b.y0, c);
  }

  // Bresenham's line from (x0, y0) to (x1, y1), both ends included, with a
  // square pen `thickness` pixels wide; `dash` > 0 alternates dash pixels on
  // and dash pixels off along the line.
  void line(int x0, int y0, int x1, int y1, Color c, int thickness = 1, int dash = 0) {
    const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
    const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
    const int lo = -(thickness - 1) / 2, hi = lo + thickness - 1;
    int err = dx + dy;
    for (int step = 0;; ++step) {
      if (dash <= 0 || (step / dash) % 2 == 0)
        for (int oy = lo; oy <= hi; ++oy)
          for (int ox = lo; ox <= hi; ++ox) blend(x0 + ox, y0 + oy, c);
      if (x0 == x1 && y0 == y1) break;
      const int e2 = 2 * err;
      if (e2 >= dy) err += dy, x0 += sx;
      if (e2 <= dx) err += dx, y0 += sy;
    }
  }

 private:
  int width_, height_;
  std::vector<std::uint8_t> rgb_;
};

// ---------------------------------------------------------------- text

constexpr int kTextScale = 2;   // Titles, tick labels, legend: 10x14-pixel capitals.
constexpr int kLabelScale = 1;  // Labels of the points on the Pareto front.

int cap_height(int scale) { return font::kCapHeight * scale; }
int line_height(int scale) { return font::kGlyphHeight * scale; }

// The characters the font can draw: printable ASCII as is, '?' for a control
// byte and for each UTF-8 sequence (its continuation bytes dropped).
std::string printable(std::string_view text) {
  std::string out;
  bool in_sequence = false;
  for (const char ch : text) {
    const auto byte = static_cast<unsigned char>(ch);
    if (byte >= 0x80 && byte < 0xC0 && in_sequence) continue;
    in_sequence = byte >= 0xC0;
    out += byte >= 32 && byte <= 126 ? ch : '?';
  }
  return out;
}

int text_width(std::string_view text, int scale) {
  return text.empty() ? 0 : static_cast<int>(text.size()) * font::kAdvance * scale - scale;
}

// `text` (printable) cut to at most `max_width` pixels, ending in "..." if cut.
std::string fit(std::string text, int scale, int max_width) {
  if (text_width(text, scale) <= max_width) return text;
  const int chars = (max_width + scale) / (font::kAdvance * scale);
  if (chars <= 3) return text.substr(0, std::max(chars, 0));
  return text.substr(0, chars - 3) + "...";
}

// One glyph as a (5 * scale) x (9 * scale) mask. Scale 2 uses Scale2x (EPX),
// which fills the inner corner of each diagonal step so that slanted strokes
// come out as lines rather than staircases; other scales repeat pixels.
std::vector<std::uint8_t> glyph_mask(char c, int scale) {
  const std::uint8_t* rows = font::glyph(c);
  auto at = [rows](int x, int y) {
    return x >= 0 && y >= 0 && x < font::kGlyphWidth && y < font::kGlyphHeight &&
           ((rows[y] >> (font::kGlyphWidth - 1 - x)) & 1) != 0;
  };
  const int w = font::kGlyphWidth * scale, h = font::kGlyphHeight * scale;
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(w) * h);
  for (int y = 0; y < font::kGlyphHeight; ++y)
    for (int x = 0; x < font::kGlyphWidth; ++x) {
      const bool p = at(x, y);
      if (scale == 2) {
        const bool a = at(x, y - 1), b = at(x + 1, y), c2 = at(x - 1, y), d = at(x, y + 1);
        const bool e[4] = {(c2 == a && c2 != d && a != b) ? a : p, (a == b && a != c2 && b != d) ? b : p,
                           (d == c2 && d != b && c2 != a) ? c2 : p, (b == d && b != a && d != c2) ? d : p};
        for (int i = 0; i < 4; ++i) mask[static_cast<std::size_t>(2 * y + i / 2) * w + 2 * x + i % 2] = e[i];
      } else {
        for (int sy = 0; sy < scale; ++sy)
          for (int sx = 0; sx < scale; ++sx) mask[static_cast<std::size_t>(y * scale + sy) * w + x * scale + sx] = p;
      }
    }
  return mask;
}

// Draws printable `text` with the top-left corner of its first cell at (x, y).
// With `upward` the text reads from bottom to top (for the y axis title):
// (x, y) is then the bottom-left corner of the rotated text.
void draw_text(Canvas& canvas, int x, int y, std::string_view text, int scale, Color color, bool upward = false) {
  const int w = font::kGlyphWidth * scale, h = font::kGlyphHeight * scale;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto mask = glyph_mask(text[i], scale);
    const int origin = static_cast<int>(i) * font::kAdvance * scale;
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u)
        if (mask[static_cast<std::size_t>(v) * w + u]) {
          if (upward)
            canvas.blend(x + v, y - (origin + u), color);
          else
            canvas.blend(x + origin + u, y + v, color);
        }
  }
}

// Text with a white outline, legible over grid lines and markers.
void draw_text_on_halo(Canvas& canvas, int x, int y, std::string_view text, int scale, Color color) {
  for (int oy = -1; oy <= 1; ++oy)
    for (int ox = -1; ox <= 1; ++ox)
      if (ox || oy) draw_text(canvas, x + ox, y + oy, text, scale, kWhite);
  draw_text(canvas, x, y, text, scale, color);
}

// ---------------------------------------------------------------- markers

enum class Shape { kCircle, kSquare, kTriangle, kDiamond, kTriangleDown, kPlus };
constexpr std::array<Shape, 6> kShapes = {Shape::kCircle,  Shape::kSquare,       Shape::kTriangle,
                                          Shape::kDiamond, Shape::kTriangleDown, Shape::kPlus};

constexpr double kMarkerRadius = 5.5;
constexpr double kRingRadius = 10.0;  // Outer radius of the ring around a Pareto-optimal point.

// Whether offset (dx, dy) from the centre is inside `shape` of nominal radius
// r, the outline pulled in by `inset` pixels (an inset of the stroke width
// gives the inside of the stroke). Polygons are intersections of half-planes,
// so the inset is the same width on every side.
bool inside(Shape shape, double dx, double dy, double r, double inset) {
  auto half_planes = [&](std::initializer_list<std::array<double, 3>> planes) {  // {nx, ny, distance}
    for (const auto& p : planes)
      if (p[0] * dx + p[1] * dy > p[2] - inset) return false;
    return true;
  };
  constexpr double kS = 0.8660254037844386;  // sin 60 degrees.
  constexpr double kD = 0.7071067811865476;  // 1 / sqrt 2.
  switch (shape) {
    case Shape::kCircle:
      return std::hypot(dx, dy) <= r - inset;
    case Shape::kSquare: {
      const double a = 0.88 * r;
      return half_planes({{{1, 0, a}}, {{-1, 0, a}}, {{0, 1, a}}, {{0, -1, a}}});
    }
    case Shape::kDiamond: {
      const double a = 0.9 * r;
      return half_planes({{{kD, kD, a}}, {{-kD, kD, a}}, {{kD, -kD, a}}, {{-kD, -kD, a}}});
    }
    case Shape::kTriangle:
    case Shape::kTriangleDown: {
      const double a = 0.74 * r;  // Inradius; the centroid sits on the centre, nudged down a little.
      const double s = shape == Shape::kTriangle ? 1 : -1;
      dy = s * (dy - s * 0.1 * r);
      return half_planes({{{0, 1, a}}, {{kS, -0.5, a}}, {{-kS, -0.5, a}}});
    }
    case Shape::kPlus: {
      const double arm = 1.1 * r, half = 0.36 * r;
      const bool across = std::abs(dx) <= arm - inset && std::abs(dy) <= half - inset;
      const bool down = std::abs(dy) <= arm - inset && std::abs(dx) <= half - inset;
      return across || down;
    }
  }
  return false;
}

// A marker centred on (cx, cy), anti-aliased by 4x4 supersampling: filled in
// `color` with a darker 1-pixel edge, or only a 2-pixel outline if hollow.
void draw_marker(Canvas& canvas, double cx, double cy, Shape shape, double r, Color color, bool hollow) {
  const double stroke = hollow ? 2.0 : 1.0;
  const Color edge = hollow ? color : darker(color);
  const int reach = static_cast<int>(std::ceil(1.3 * r)) + 1;
  const int px = static_cast<int>(std::floor(cx)), py = static_cast<int>(std::floor(cy));
  for (int y = py - reach; y <= py + reach; ++y)
    for (int x = px - reach; x <= px + reach; ++x) {
      int outer = 0, inner = 0;
      for (int sy = 0; sy < 4; ++sy)
        for (int sx = 0; sx < 4; ++sx) {
          const double dx = x + (sx + 0.5) / 4 - cx, dy = y + (sy + 0.5) / 4 - cy;
          if (!inside(shape, dx, dy, r, 0)) continue;
          ++outer;
          if (inside(shape, dx, dy, r, stroke)) ++inner;
        }
      if (!hollow) canvas.blend(x, y, color, inner / 16.0);
      // Over the fill, the edge's share of what the fill left uncovered.
      if (outer > inner) canvas.blend(x, y, edge, (outer - inner) / (hollow ? 16.0 : 16.0 - inner));
    }
}

void draw_ring(Canvas& canvas, double cx, double cy) {
  const int reach = static_cast<int>(kRingRadius) + 2;
  const int px = static_cast<int>(std::floor(cx)), py = static_cast<int>(std::floor(cy));
  for (int y = py - reach; y <= py + reach; ++y)
    for (int x = px - reach; x <= px + reach; ++x) {
      int hits = 0;
      for (int sy = 0; sy < 4; ++sy)
        for (int sx = 0; sx < 4; ++sx) {
          const double d = std::hypot(x + (sx + 0.5) / 4 - cx, y + (sy + 0.5) / 4 - cy);
          if (d <= kRingRadius && d >= kRingRadius - 2) ++hits;
        }
      canvas.blend(x, y, kFront, hits / 16.0);
    }
}

// ---------------------------------------------------------------- axes

// The text of tick values on a linear axis with ticks `step` apart.
std::string linear_label(double v, double step, bool scientific) {
  char buffer[64];
  // A degenerate axis (all values equal) has no step: log10(0) is -inf,
  // which no int holds (UBSan found it).
  if (!(step > 0) || !std::isfinite(step) || !std::isfinite(v)) {
    std::snprintf(buffer, sizeof buffer, "%g", v);
    return buffer;
  }
  if (std::abs(v) < step * 1e-6) return "0";
  const int step_exp = static_cast<int>(std::floor(std::log10(step) + 1e-9));
  if (!scientific) {
    std::snprintf(buffer, sizeof buffer, "%.*f", std::clamp(-step_exp, 0, 15), v);
    return buffer;
  }
  const int exp = static_cast<int>(std::floor(std::log10(std::abs(v)) + 1e-9));
  std::snprintf(buffer, sizeof buffer, "%.*e", std::clamp(exp - step_exp, 0, 15), v);
  // "1.5e-05" -> "1.5e-5", "2e+06" -> "2e6".
  std::string s = buffer;
  const auto e = s.find('e');
  std::string mantissa = s.substr(0, e), exponent = s.substr(e + 1);
  const bool negative = exponent[0] == '-';
  exponent = exponent.substr(1);
  exponent.erase(0, std::min(exponent.find_first_not_of('0'), exponent.size() - 1));
  return fmt::format("{}e{}{}", mantissa, negative ? "-" : "", exponent);
}

// 10^d written out ("0.01", "1000") or as "1e-7".
std::string decade_label(int d, bool plain) {
  if (!plain) return fmt::format("1e{}", d);
  if (d >= 0) return fmt::format("1{}", std::string(d, '0'));
  return fmt::format("0.{}1", std::string(-d - 1, '0'));
}

struct Axis {
  bool log = false;
  long double lo = 0, hi = 1;  // Ends of the axis, in axis units: log10 of the value on a log axis.
  double p0 = 0, p1 = 1;       // Their pixel positions.
  struct Tick {
    long double at;
    std::string label;  // Empty: a tick and grid line only.
  };
  std::vector<Tick> major;
  std::vector<long double> minor;

  double pixel(long double at) const { return p0 + static_cast<double>((at - lo) / (hi - lo)) * (p1 - p0); }
  // Axis units of a value; a value <= 0 on a log axis goes to the minimum.
  long double units(double v, bool* clamped) const {
    *clamped = log && v <= 0;
    if (!log) return v;
    return *clamped ? lo : std::log10(static_cast<long double>(v));
  }
};

// Space between two labels along an axis.
int label_extent(const std::string& label, bool horizontal) {
  return horizontal ? text_width(label, kTextScale) + 16 : cap_height(kTextScale) + 12;
}

// The decade just at or below/above log10(v), snapping to an exact power of ten.
long double decade_floor(double v) {
  const long double l = std::log10(static_cast<long double>(v)), r = std::round(l);
  return std::abs(l - r) < 1e-9L ? r : std::floor(l);
}
long double decade_ceil(double v) {
  const long double l = std::log10(static_cast<long double>(v)), r = std::round(l);
  return std::abs(l - r) < 1e-9L ? r : std::ceil(l);
}

// An axis spanning `values` (finite) from pixel p0 to p1: whole decades on a
// log axis, round steps on a linear one. Values <= 0 on a log axis add a
// decade below the others, so that at the minimum they are apart from them.
Axis make_axis(bool log, const std::vector<double>& values, double p0, double p1, bool horizontal) {
  Axis axis;
  axis.log = log;
  axis.p0 = p0, axis.p1 = p1;
  const double length = std::abs(p1 - p0);
  if (log) {
    double min = std::numeric_limits<double>::infinity(), max = 0;
    bool nonpositive = false;
    for (const double v : values)
      if (v > 0)
        min = std::min(min, v), max = std::max(max, v);
      else
        nonpositive = true;
    if (max > 0) {
      axis.lo = decade_floor(min), axis.hi = decade_ceil(max);
      if (axis.lo == axis.hi) axis.lo -= 1, axis.hi += 1;
      if (nonpositive) axis.lo -= 1;
    }
    const int lo = static_cast<int>(axis.lo), hi = static_cast<int>(axis.hi);
    const bool plain = lo >= -3 && hi <= 3;
    int need = 0;
    for (int d = lo; d <= hi; ++d) need = std::max(need, label_extent(decade_label(d, plain), horizontal));
    const double per_decade = length / (hi - lo);
    int stride = 1;
    for (const int k : {1, 2, 3, 5, 10, 20, 25, 50, 100, 200}) {
      stride = k;
      if (k * per_decade >= need) break;
    }
    for (int d = lo; d <= hi; ++d) {
      const bool labelled = ((d % stride) + stride) % stride == 0;
      if (labelled || per_decade >= 6) axis.major.push_back({static_cast<long double>(d), labelled ? decade_label(d, plain) : ""});
    }
    if (per_decade >= 40)
      for (int d = lo; d < hi; ++d)
        for (int m = 2; m <= 9; ++m) axis.minor.push_back(d + std::log10(static_cast<long double>(m)));
    return axis;
  }

  long double min = 0, max = 1;
  if (!values.empty()) {
    min = *std::min_element(values.begin(), values.end());
    max = *std::max_element(values.begin(), values.end());
    if (min == max) {
      const long double half = min == 0 ? 1 : std::abs(min) / 2;
      min -= half, max += half;
    }
  }
  const int target = std::clamp(static_cast<int>(length / (horizontal ? 110 : 70)), 3, 10);
  const long double raw = (max - min) / (target - 1);
  const long double magnitude = std::pow(10.0L, std::floor(std::log10(raw)));
  const long double f = raw / magnitude;
  const long double step = (f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10) * magnitude;
  axis.lo = std::floor(min / step) * step, axis.hi = std::ceil(max / step) * step;
  const long double big = std::max(std::abs(axis.lo), std::abs(axis.hi));
  const bool scientific = big >= 1e6L || big < 1e-3L;
  const auto count = static_cast<long long>(std::llround((axis.hi - axis.lo) / step));
  auto label_of = [&](long long i) {  // No label for a tick past the range of a double.
    const auto v = static_cast<double>(axis.lo + i * step);
    return std::isfinite(v) ? linear_label(v, static_cast<double>(step), scientific) : std::string();
  };
  int need = 0;
  for (long long i = 0; i <= count; ++i) need = std::max(need, label_extent(label_of(i), horizontal));
  const double per_step = length / static_cast<double>(count);
  int stride = 1;
  while (stride * per_step < need && stride < count) ++stride;
  const auto first = static_cast<long long>(std::llround(axis.lo / step));  // Index of lo counted from 0.
  for (long long i = 0; i <= count; ++i) {
    const bool labelled = ((first + i) % stride + stride) % stride == 0;
    axis.major.push_back({axis.lo + i * step, labelled ? label_of(i) : ""});
  }
  return axis;
}

// ---------------------------------------------------------------- PNG

Result<std::string> to_png(Canvas& canvas) {
  auto png = image::encode_png(static_cast<std::uint32_t>(canvas.width()), static_cast<std::uint32_t>(canvas.height()),
                               image::PngColor::Rgb, canvas.pixels());
  if (!png) return make<diag::Misuse>(fmt::format("cannot encode the plot as PNG: {}", png.errors().front().message));
  return png;
}

// ---------------------------------------------------------------- plot

struct Placed {
  std::size_t series, point;
  double px, py;
  bool clamped;  // A coordinate <= 0 on a log axis, drawn at the axis minimum.
};

std::string series_name(const ScatterPlot& plot, std::size_t s) {
  return plot.series[s].name.empty() ? fmt::format("series {}", s + 1) : printable(plot.series[s].name);
}

Color series_color(std::size_t s) { return kPalette[s % kPalette.size()]; }
Shape series_shape(std::size_t s) { return kShapes[s % kShapes.size()]; }

}  // namespace

Result<std::string> render_png(const ScatterPlot& plot) {
  const int width = plot.width, height = plot.height;
  if (width < 400 || height < 300 || width > 8192 || height > 8192)
    return make<diag::Misuse>(fmt::format("plot size {}x{} is outside 400x300 to 8192x8192", width, height));
  Canvas canvas(width, height);

  // Points that can be drawn, and the values the axes must span.
  std::vector<double> xs, ys;
  for (const auto& series : plot.series)
    for (const auto& p : series.points)
      if (std::isfinite(p.x) && std::isfinite(p.y)) xs.push_back(p.x), ys.push_back(p.y);

  // Layout: the frame of the plot area and, 12 pixels inside it, the ends of the axes.
  const int pad = 12, tick = 5;
  const std::string title = printable(plot.title), x_title = printable(plot.x_label),
                    y_title = printable(plot.y_label);
  const int top = title.empty() ? 20 : 20 + line_height(kTextScale) + 14;
  const int bottom =
      height - (tick + 8 + cap_height(kTextScale) + (x_title.empty() ? 14 : 16 + line_height(kTextScale) + 10));
  const Axis y_axis = make_axis(plot.log_y, ys, bottom - pad, top + pad, false);
  int y_labels = 0;
  for (const auto& t : y_axis.major) y_labels = std::max(y_labels, text_width(t.label, kTextScale));
  const int left = 14 + (y_title.empty() ? 0 : line_height(kTextScale) + 12) + y_labels + 8 + tick;
  int right = width - 24;
  Axis x_axis = make_axis(plot.log_x, xs, left + pad, right - pad, true);
  // Room for the half of the last label that sticks out past the frame.
  if (const auto& last = x_axis.major.back(); !last.label.empty()) {
    const int overhang = static_cast<int>(x_axis.pixel(last.at)) + text_width(last.label, kTextScale) / 2 + 6 - width;
    if (overhang > 0) {
      right -= overhang;
      x_axis = make_axis(plot.log_x, xs, left + pad, right - pad, true);
    }
  }
  const Box frame{left, top, right, bottom};

  std::vector<Placed> placed;
  bool any_clamped = false;
  for (std::size_t s = 0; s < plot.series.size(); ++s)
    for (std::size_t i = 0; i < plot.series[s].points.size(); ++i) {
      const Point& p = plot.series[s].points[i];
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
      bool cx = false, cy = false;
      const long double ux = x_axis.units(p.x, &cx), uy = y_axis.units(p.y, &cy);
      placed.push_back({s, i, x_axis.pixel(ux), y_axis.pixel(uy), cx || cy});
      any_clamped = any_clamped || cx || cy;
    }
  auto find_placed = [&](std::size_t s, std::size_t i) -> const Placed& {
    return *std::lower_bound(placed.begin(), placed.end(), std::make_pair(s, i), [](const Placed& a, const auto& key) {
      return std::make_pair(a.series, a.point) < key;
    });
  };
  std::vector<std::pair<std::size_t, std::size_t>> front;
  if (plot.mark_pareto_front) front = pareto_front(plot);

  // Grid, frame, ticks and tick labels.
  for (const auto& t : x_axis.major) {
    const int x = static_cast<int>(std::lround(x_axis.pixel(t.at)));
    canvas.line(x, top + 1, x, bottom - 1, kGrid);
  }
  for (const auto& t : y_axis.major) {
    const int y = static_cast<int>(std::lround(y_axis.pixel(t.at)));
    canvas.line(left + 1, y, right - 1, y, kGrid);
  }
  canvas.outline(frame, kFrame);
  for (const auto& t : x_axis.major) {
    const int x = static_cast<int>(std::lround(x_axis.pixel(t.at)));
    canvas.line(x, bottom, x, bottom + tick, kFrame);
    if (!t.label.empty())
      draw_text(canvas, x - text_width(t.label, kTextScale) / 2, bottom + tick + 6, t.label, kTextScale, kText);
  }
  for (const long double m : x_axis.minor) {
    const int x = static_cast<int>(std::lround(x_axis.pixel(m)));
    canvas.line(x, bottom, x, bottom + tick - 2, kFrame);
  }
  for (const auto& t : y_axis.major) {
    const int y = static_cast<int>(std::lround(y_axis.pixel(t.at)));
    canvas.line(left - tick, y, left, y, kFrame);
    if (!t.label.empty())
      draw_text(canvas, left - tick - 6 - text_width(t.label, kTextScale), y - cap_height(kTextScale) / 2, t.label,
                kTextScale, kText);
  }
  for (const long double m : y_axis.minor) {
    const int y = static_cast<int>(std::lround(y_axis.pixel(m)));
    canvas.line(left - tick + 2, y, left, y, kFrame);
  }

  // Titles.
  if (!title.empty()) {
    const std::string t = fit(title, kTextScale, width - 20);
    const int x = (width - text_width(t, kTextScale)) / 2;
    draw_text(canvas, x, 20, t, kTextScale, kText);
    draw_text(canvas, x + 1, 20, t, kTextScale, kText);  // Bold.
  }
  if (!x_title.empty()) {
    const std::string t = fit(x_title, kTextScale, right - left);
    draw_text(canvas, (left + right - text_width(t, kTextScale)) / 2, height - 10 - line_height(kTextScale), t,
              kTextScale, kText);
  }
  if (!y_title.empty()) {
    const std::string t = fit(y_title, kTextScale, bottom - top);
    draw_text(canvas, 14, (top + bottom + text_width(t, kTextScale)) / 2, t, kTextScale, kText, true);
  }

  // The Pareto front: a step line along the edge of the region it dominates,
  // dashed where it runs on to the frame, under the markers.
  if (front.size() > 0) {
    std::vector<std::pair<int, int>> corners;
    for (const auto& [s, i] : front) {
      const Placed& p = find_placed(s, i);
      corners.emplace_back(static_cast<int>(std::lround(p.px)), static_cast<int>(std::lround(p.py)));
    }
    canvas.line(corners.front().first, top + 2, corners.front().first, corners.front().second, kFront, 1, 4);
    for (std::size_t k = 0; k + 1 < corners.size(); ++k) {
      const auto [x0, y0] = corners[k];
      const auto [x1, y1] = corners[k + 1];
      canvas.line(x0, y0, x1, y0, kFront, 2);
      canvas.line(x1, y0, x1, y1, kFront, 2);
    }
    canvas.line(corners.back().first, corners.back().second, right - 2, corners.back().second, kFront, 1, 4);
  }

  for (const Placed& p : placed)
    draw_marker(canvas, p.px, p.py, series_shape(p.series), kMarkerRadius, series_color(p.series), p.clamped);
  for (const auto& [s, i] : front) {
    const Placed& p = find_placed(s, i);
    draw_ring(canvas, p.px, p.py);
  }

  // Legend: the corner of the plot area it hides the fewest points in.
  struct Entry {
    std::string text;
    enum { kSeries, kFront, kClamped, kMore } kind;
    std::size_t series = 0;
  };
  std::vector<Entry> entries;
  for (std::size_t s = 0; s < plot.series.size(); ++s) entries.push_back({series_name(plot, s), Entry::kSeries, s});
  if (!front.empty()) entries.push_back({"Pareto front", Entry::kFront});
  if (any_clamped) entries.push_back({"<= 0, at axis minimum", Entry::kClamped});
  const int row = line_height(kTextScale) + 8, swatch = 34, margin = 10;
  const int max_rows = std::max(2, (bottom - top) * 2 / 3 / row);  // Leave most of the plot visible.
  if (static_cast<int>(entries.size()) > max_rows) {
    const std::size_t hidden = entries.size() - (max_rows - 1);
    entries.resize(max_rows - 1);
    entries.push_back({fmt::format("({} more)", hidden), Entry::kMore});
  }
  std::vector<Box> taken;  // Legend and point labels, which must not overlap.
  if (!entries.empty()) {
    int text = 0;
    for (auto& e : entries) {
      e.text = fit(e.text, kTextScale, (right - left) / 2);
      text = std::max(text, text_width(e.text, kTextScale));
    }
    const int w = 10 + swatch + text + 12, h = 8 + static_cast<int>(entries.size()) * row;
    const std::array<Box, 4> corners = {{
        {right - margin - w, top + margin, right - margin, top + margin + h},        // top right
        {left + margin, top + margin, left + margin + w, top + margin + h},          // top left
        {right - margin - w, bottom - margin - h, right - margin, bottom - margin},  // bottom right
        {left + margin, bottom - margin - h, left + margin + w, bottom - margin},    // bottom left
    }};
    Box best = corners[0];
    std::size_t best_hidden = std::numeric_limits<std::size_t>::max();
    for (const Box& b : corners) {
      std::size_t hidden = 0;
      const int r = static_cast<int>(kRingRadius);
      for (const Placed& p : placed)
        if (b.intersects(Box{static_cast<int>(p.px) - r, static_cast<int>(p.py) - r, static_cast<int>(p.px) + r,
                             static_cast<int>(p.py) + r}))
          ++hidden;
      if (hidden < best_hidden) best = b, best_hidden = hidden;
    }
    taken.push_back(best);
    canvas.fill(best, kWhite);
    canvas.outline(best, kLegendEdge);
    for (std::size_t k = 0; k < entries.size(); ++k) {
      const Entry& e = entries[k];
      const int cy = best.y0 + 4 + static_cast<int>(k) * row + row / 2;
      const int cx = best.x0 + 10 + swatch / 2;
      if (e.kind == Entry::kSeries) {
        draw_marker(canvas, cx, cy, series_shape(e.series), kMarkerRadius, series_color(e.series), false);
      } else if (e.kind == Entry::kFront) {
        canvas.line(best.x0 + 10, cy, best.x0 + 10 + swatch, cy, kFront, 2);
        draw_ring(canvas, cx, cy);
      } else if (e.kind == Entry::kClamped) {
        draw_marker(canvas, cx, cy, Shape::kCircle, kMarkerRadius, kClamped, true);
      }
      draw_text(canvas, best.x0 + 10 + swatch + 8, cy - cap_height(kTextScale) / 2, e.text, kTextScale, kText);
    }
  }

  // Labels of the Pareto-optimal points, diagonally off the ring, where one
  // fits without covering the legend, another label or another ring.
  std::vector<Box> rings;
  for (const auto& [s, i] : front) {
    const Placed& p = find_placed(s, i);
    rings.push_back(Box{static_cast<int>(p.px - kRingRadius), static_cast<int>(p.py - kRingRadius),
                        static_cast<int>(p.px + kRingRadius), static_cast<int>(p.py + kRingRadius)});
  }
  const Box inner{left + 2, top + 2, right - 2, bottom - 2};
  for (std::size_t k = 0; k < front.size(); ++k) {
    const auto [s, i] = front[k];
    const std::string label = fit(printable(plot.series[s].points[i].label), kLabelScale, (right - left) / 3);
    if (label.empty()) continue;
    const Placed& p = find_placed(s, i);
    const int w = text_width(label, kLabelScale), h = cap_height(kLabelScale);
    const int off = static_cast<int>(kRingRadius * 0.7) + 2, x = static_cast<int>(p.px), y = static_cast<int>(p.py);
    const std::array<Box, 4> options = {{
        {x + off, y - off - h, x + off + w, y - off},  // upper right
        {x + off, y + off, x + off + w, y + off + h},  // lower right
        {x - off - w, y - off - h, x - off, y - off},  // upper left
        {x - off - w, y + off, x - off, y + off + h},  // lower left
    }};
    for (const Box& b : options) {
      const Box halo{b.x0 - 1, b.y0 - 1, b.x1 + 1, b.y1 + 1};
      auto hits = [&halo](const Box& t) { return t.intersects(halo); };
      bool blocked = !halo.inside(inner) || std::any_of(taken.begin(), taken.end(), hits);
      for (std::size_t r = 0; r < rings.size() && !blocked; ++r) blocked = r != k && hits(rings[r]);
      if (blocked) continue;
      draw_text_on_halo(canvas, b.x0, b.y0, label, kLabelScale, kText);
      taken.push_back(halo);
      break;
    }
  }

  return to_png(canvas);
}

}  // namespace phongc::report
