#pragma once
// Scatter plots of measurements (e.g. cost against error of the generated
// variants) rendered to PNG, with the Pareto front marked. Self-contained:
// libpng for the file, a built-in bitmap font (font.h) for the text.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "common/diagnostic.h"

namespace phongc::report {

struct Point {
  double x = 0, y = 0;  // e.g. x = seconds per 1M samples, y = max relative error.
  std::string label;    // Written next to the point when it is on the marked Pareto front.
};

struct Series {
  std::string name;  // Legend entry; "series N" (1-based) when empty.
  std::vector<Point> points;
};

struct ScatterPlot {
  std::string title, x_label, y_label;
  bool log_x = true, log_y = true;
  std::vector<Series> series;     // Each gets its own colour and marker shape (legend).
  bool mark_pareto_front = true;  // The points of pareto_front(): a step line and a ring.
  int width = 900, height = 600;  // Pixels; 400x300 to 8192x8192.
};

// Indices (series, point) of the Pareto-optimal points, lower x and lower y
// being better: those that no other point dominates, a point dominating
// another when its x <= and y <= and one of the two is strictly less. Equal
// points do not dominate each other, so all copies of an optimal point are on
// the front. Points with a NaN or infinite coordinate take no part; values
// are compared as given, whatever the axes' scales. Ordered by increasing x
// (so decreasing y), equal points by (series, point).
std::vector<std::pair<std::size_t, std::size_t>> pareto_front(const ScatterPlot& plot);

// The plot as a PNG (8-bit RGB, plot.width x plot.height): title, framed
// axes with ticks, grid and labels (powers of ten on log axes, round numbers
// on linear ones), axis titles, a legend in the corner covering the fewest
// points, and the Pareto front if asked. Points with a NaN or infinite
// coordinate are skipped. On a log axis a value <= 0 cannot be placed: the
// point is drawn at the axis minimum, hollow (the legend then says so).
// Deterministic: the same plot gives the same bytes (no time or text chunks,
// fixed compression settings). Text is printable ASCII; other bytes show as
// '?' (one per UTF-8 character). Fails only for a size out of range or a
// libpng error.
Result<std::string> render_png(const ScatterPlot& plot);

}  // namespace phongc::report
