#include "report/plot.h"

#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>

namespace phongc::report {
namespace {

using Front = std::vector<std::pair<std::size_t, std::size_t>>;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

ScatterPlot one_series(std::vector<Point> points) {
  ScatterPlot plot;
  plot.series.push_back({"s", std::move(points)});
  return plot;
}

TEST(ParetoFront, EmptyAndSinglePoint) {
  EXPECT_TRUE(pareto_front(ScatterPlot{}).empty());
  EXPECT_TRUE(pareto_front(one_series({})).empty());
  EXPECT_EQ(pareto_front(one_series({{3, 4, ""}})), (Front{{0, 0}}));
}

TEST(ParetoFront, DropsDominatedPointsAndOrdersByX) {
  // (3, 4) is dominated by (2, 3); (5, 5) by everything before it.
  const auto plot = one_series({{4, 1, ""}, {3, 4, ""}, {1, 5, ""}, {5, 5, ""}, {2, 3, ""}});
  EXPECT_EQ(pareto_front(plot), (Front{{0, 2}, {0, 4}, {0, 0}}));
}

TEST(ParetoFront, SpansAllSeries) {
  ScatterPlot plot;
  plot.series.push_back({"a", {{1, 10, ""}, {5, 5, ""}}});
  plot.series.push_back({"b", {{2, 2, ""}, {6, 6, ""}}});
  plot.series.push_back({"c", {}});
  plot.series.push_back({"d", {{10, 1, ""}}});
  EXPECT_EQ(pareto_front(plot), (Front{{0, 0}, {1, 0}, {3, 0}}));
}

TEST(ParetoFront, Ties) {
  // Equal points do not dominate each other: both copies stay, in (series, point) order.
  ScatterPlot plot;
  plot.series.push_back({"a", {{1, 1, ""}}});
  plot.series.push_back({"b", {{1, 1, ""}}});
  EXPECT_EQ(pareto_front(plot), (Front{{0, 0}, {1, 0}}));
  // Same x: the lower y dominates. Same y: the lower x dominates.
  EXPECT_EQ(pareto_front(one_series({{1, 2, ""}, {1, 1, ""}})), (Front{{0, 1}}));
  EXPECT_EQ(pareto_front(one_series({{2, 1, ""}, {1, 1, ""}})), (Front{{0, 1}}));
  // A point tied in x with one optimal point and in y with another is dominated.
  EXPECT_EQ(pareto_front(one_series({{1, 3, ""}, {2, 1, ""}, {2, 3, ""}, {1, 3, ""}})),
            (Front{{0, 0}, {0, 3}, {0, 1}}));
}

TEST(ParetoFront, SkipsNonFiniteAndComparesValuesAsGiven) {
  EXPECT_EQ(pareto_front(one_series({{kNaN, 0, ""}, {1, -kInf, ""}, {kInf, 0, ""}, {2, 2, ""}, {3, kNaN, ""}})),
            (Front{{0, 3}}));
  // Zero and negative values count as such, whatever the scale of the axes.
  EXPECT_EQ(pareto_front(one_series({{0, 5, ""}, {1, 1, ""}, {2, -1, ""}})), (Front{{0, 0}, {0, 1}, {0, 2}}));
}

// ---------------------------------------------------------------- rendering

struct Decoded {
  bool ok = false;
  std::uint32_t width = 0, height = 0, format = 0;
  std::vector<std::uint8_t> rgb;
  std::array<std::uint8_t, 3> at(std::uint32_t x, std::uint32_t y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
  bool has_colour(std::array<std::uint8_t, 3> c) const {
    for (std::size_t i = 0; i + 2 < rgb.size(); i += 3)
      if (rgb[i] == c[0] && rgb[i + 1] == c[1] && rgb[i + 2] == c[2]) return true;
    return false;
  }
};

Decoded decode(const std::string& bytes) {
  Decoded d;
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, bytes.data(), bytes.size())) return d;
  d.format = image.format;
  image.format = PNG_FORMAT_RGB;
  d.rgb.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, d.rgb.data(), 0, nullptr)) {
    png_image_free(&image);
    return d;
  }
  d.ok = true;
  d.width = image.width, d.height = image.height;
  return d;
}

// The chunk types of a PNG, in order.
std::vector<std::string> chunks(const std::string& png) {
  std::vector<std::string> types;
  for (std::size_t at = 8; at + 12 <= png.size();) {
    const auto byte = [&](std::size_t i) { return static_cast<std::uint32_t>(static_cast<unsigned char>(png[i])); };
    const std::uint32_t length = byte(at) << 24 | byte(at + 1) << 16 | byte(at + 2) << 8 | byte(at + 3);
    types.push_back(png.substr(at + 4, 4));
    at += 12 + length;
  }
  return types;
}

// Renders and checks that the result is a PNG of the plot's size.
Decoded render_ok(const ScatterPlot& plot) {
  const auto png = render_png(plot);
  EXPECT_TRUE(png.ok()) << (png.ok() ? "" : format(png.errors()));
  if (!png.ok()) return {};
  EXPECT_EQ(png->substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  Decoded d = decode(*png);
  EXPECT_TRUE(d.ok);
  EXPECT_EQ(d.width, static_cast<std::uint32_t>(plot.width));
  EXPECT_EQ(d.height, static_cast<std::uint32_t>(plot.height));
  EXPECT_EQ(d.format, static_cast<std::uint32_t>(PNG_FORMAT_RGB));  // 8-bit RGB, no alpha.
  return d;
}

// Seconds per 1M samples against maximum relative error, like the variants of
// a generated shader.
ScatterPlot example() {
  ScatterPlot plot;
  plot.title = "Specular pow() variants: cost against accuracy";
  plot.x_label = "seconds per 1M samples";
  plot.y_label = "max relative error";
  plot.series.push_back({"reference pow()", {{2.1e-3, 1.2e-7, "pow"}}});
  plot.series.push_back({"minimax polynomial",
                         {{3.2e-4, 4.1e-3, "deg2"},
                          {4.0e-4, 2.5e-4, "deg3"},
                          {4.9e-4, 1.6e-5, "deg4"},
                          {5.8e-4, 9.0e-7, "deg5"},
                          {6.9e-4, 6.0e-8, "deg6"},
                          {8.3e-4, 5.5e-8, "deg7"}}});
  plot.series.push_back({"lookup table",
                         {{2.6e-4, 2.2e-2, "LUT64"},
                          {3.1e-4, 1.4e-3, "LUT256"},
                          {4.4e-4, 9.5e-5, "LUT1024"},
                          {9.8e-4, 6.1e-6, "LUT4096"}}});
  plot.series.push_back({"exp2(log2) split", {{1.3e-3, 3.0e-6, "e2l2"}, {1.6e-3, 2.4e-7, "e2l2 fma"}}});
  plot.series.push_back({"Schlick", {{1.9e-4, 8.0e-2, "schlick"}, {2.3e-4, 3.1e-2, "schlick2"}}});
  return plot;
}

TEST(RenderPng, ValidPngOfTheRightSizeWithOnlyFixedChunks) {
  const auto png = render_png(example());
  ASSERT_TRUE(png.ok()) << format(png.errors());
  const auto types = chunks(*png);
  EXPECT_EQ(std::set<std::string>(types.begin(), types.end()),
            (std::set<std::string>{"IHDR", "sRGB", "IDAT", "IEND"}));  // No tIME, no text.
  EXPECT_EQ(types.back(), "IEND");
  const Decoded d = render_ok(example());
  EXPECT_EQ(d.width, 900u);
  EXPECT_EQ(d.height, 600u);
  EXPECT_EQ(d.at(0, 0), (std::array<std::uint8_t, 3>{255, 255, 255}));
  EXPECT_TRUE(d.has_colour({0, 114, 178}));  // The first series' colour (a marker's inside).
  EXPECT_TRUE(d.has_colour({213, 94, 0}));   // The second's.

  std::ofstream(std::filesystem::temp_directory_path() / "plot_example.png", std::ios::binary) << *png;
}

TEST(RenderPng, Deterministic) {
  const auto a = render_png(example()), b = render_png(example());
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(*a, *b);
  // The step line and rings are the only pixels of exactly this grey.
  EXPECT_TRUE(decode(*a).has_colour({35, 35, 35}));
  auto other = example();
  other.mark_pareto_front = false;
  const auto c = render_png(other);
  ASSERT_TRUE(c.ok());
  EXPECT_NE(*a, *c);
  EXPECT_FALSE(decode(*c).has_colour({35, 35, 35}));
}

TEST(RenderPng, OtherSizes) {
  auto plot = example();
  plot.width = 400, plot.height = 300;
  render_ok(plot);
  plot.width = 1600, plot.height = 1000;
  render_ok(plot);
  plot.width = 399;
  const auto bad = render_png(plot);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.errors()[0].message.find("399x1000"), std::string::npos);
}

TEST(RenderPng, EmptyPlots) {
  render_ok(ScatterPlot{});
  ScatterPlot plot;
  plot.series.push_back({"nothing", {}});
  plot.series.push_back({"", {}});
  render_ok(plot);
  plot.log_x = plot.log_y = false;
  render_ok(plot);
}

TEST(RenderPng, OnePointOnEitherScale) {
  for (const bool log : {true, false}) {
    auto plot = one_series({{1e-3, 1e-6, "only"}});
    plot.log_x = plot.log_y = log;
    render_ok(plot);
    plot.series[0].points[0] = {1, 1, "one"};  // An exact power of ten / a whole number.
    render_ok(plot);
    plot.series[0].points[0] = {0, 0, "zero"};
    render_ok(plot);
  }
}

TEST(RenderPng, SkipsNonFinitePoints) {
  auto plot = one_series({{kNaN, 1, "a"}, {1, kInf, "b"}, {-kInf, kNaN, "c"}});
  render_ok(plot);
  plot.series[0].points.push_back({2, 3, "d"});
  plot.series[0].points.push_back({kNaN, kNaN, "e"});
  const auto with = render_png(plot), without = render_png(one_series({{2, 3, "d"}}));
  ASSERT_TRUE(with.ok() && without.ok());
  EXPECT_EQ(*with, *without);  // Non-finite points change nothing.
}

TEST(RenderPng, NonPositiveValuesOnLogAxes) {
  auto plot = one_series({{0, 1e-5, "zero x"}, {1e-3, 0, "zero y"}, {-2, -3, "negative"}, {1e-2, 1e-7, "fine"}});
  render_ok(plot);
  const auto clamped = render_png(plot);
  // Drawn hollow: the same points with positive values look different.
  const auto positive = render_png(one_series({{1e-3, 1e-5, ""}, {1e-3, 1e-7, ""}, {1e-3, 1e-7, ""}, {1e-2, 1e-7, ""}}));
  ASSERT_TRUE(clamped.ok() && positive.ok());
  EXPECT_NE(*clamped, *positive);
  render_ok(one_series({{0, 0, ""}, {-1, -1, ""}}));  // No positive value at all.
}

TEST(RenderPng, LinearAxesAndAwkwardRanges) {
  auto plot = one_series({{-3.5, 120, "a"}, {2.25, -40, "b"}, {7, 15, "c"}});
  plot.log_x = plot.log_y = false;
  render_ok(plot);
  plot.series[0].points = {{1e-9, 2e7, ""}, {3e-9, 5e7, ""}};  // Scientific labels.
  render_ok(plot);
  plot.series[0].points = {{-1e308, -1.7e308, ""}, {1e308, 1.7e308, ""}};  // Range overflows a double.
  render_ok(plot);
  plot.series[0].points = {{5, 5, ""}, {5, 5, ""}};
  render_ok(plot);
  const double tiny = std::numeric_limits<double>::denorm_min();
  plot.series[0].points = {{tiny, -tiny, ""}, {0, -0.0, ""}};
  render_ok(plot);
  plot.series[0].points = {{kNaN, 1, ""}};
  render_ok(plot);
  auto wide = one_series({{1e-300, 1e-250, "tiny"}, {1e300, 1e250, "huge"}, {std::numeric_limits<double>::denorm_min(),
                                                                            std::numeric_limits<double>::max(), ""}});
  render_ok(wide);
}

TEST(RenderPng, LongAndOddText) {
  ScatterPlot plot = example();
  plot.title = std::string(300, 'T');
  plot.x_label = "x \xc2\xb5s / sample \x01\x7f";  // UTF-8 and control bytes.
  plot.y_label = std::string(200, 'y');
  plot.series[0].name = std::string(200, 'n');
  plot.series[1].points[0].label = std::string(200, 'l');
  render_ok(plot);
}

TEST(RenderPng, ManySeriesAndPoints) {
  ScatterPlot plot;
  for (int s = 0; s < 40; ++s) {
    Series series{std::string("series number ").append(std::to_string(s)), {}};
    for (int i = 0; i < 50; ++i)
      series.points.push_back({std::pow(10.0, -6 + 0.1 * ((s * 7 + i * 13) % 60)),
                               std::pow(10.0, -9 + 0.12 * ((s * 11 + i * 5) % 70)), std::string("p").append(std::to_string(i))});
    plot.series.push_back(std::move(series));
  }
  render_ok(plot);
}

}  // namespace
}  // namespace phongc::report
