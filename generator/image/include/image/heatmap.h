#pragma once
// The heatmap `phongc render --diff` writes: each covered pixel's error on a
// colour scale (diff_scale.h), at the render's size, with the colour bar
// beside it at its height and a title above, so that the picture is read
// whole when it is shared. One opaque image, the same bytes run to run.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/diagnostic.h"
#include "image/diff_scale.h"
#include "image/rgba8.h"

namespace phongc::image {

// The colour scale: viridis (matplotlib's, through nine anchors at 0, 1/8,
// ..., 1, linearly between), dark purple at 0 to yellow at 1; `t` is
// clamped to [0, 1].
std::array<std::uint8_t, 3> viridis(double t);
// Pixels outside their bound, whatever the scale: apart from every colour
// of viridis.
inline constexpr std::array<std::uint8_t, 3> kBeyondBound{255, 0, 255};
// The frame around the picture (title, legend) and the picture's uncovered
// pixels: two dark neutral greys, which no viridis colour is.
inline constexpr std::array<std::uint8_t, 3> kPanel{24, 24, 24};
inline constexpr std::array<std::uint8_t, 3> kUncovered{48, 48, 48};

struct HeatmapPixel {
  double value = 0;            // What the scale plots: error / bound, or display codes.
  bool outside_bound = false;  // Shown kBeyondBound, whatever the value.
};

struct HeatmapRequest {
  std::uint32_t width = 0, height = 0;              // The render's.
  std::vector<std::optional<HeatmapPixel>> pixels;  // width * height, rows from the top; none: uncovered.
  DiffScale scale = kDefaultDiffScale;
  // What was rendered (scene, tier, mesh, size), as phrases the title may
  // wrap between; what is plotted and the worst pixel follow on a line of
  // their own.
  std::vector<std::string> title;
};

// The heatmap, (width + legend) x (title + height):
// - the picture: each covered pixel viridis(bar_position(value)), or
//   kBeyondBound; uncovered ones kUncovered. The worst pixel (the largest
//   value, the first in row order among equals) is ringed in white and
//   black, the pixel itself left visible.
// - beside it, at its height: the colour bar, its ticks and labels, a
//   kBeyondBound swatch labelled ">bound" under it, and an arrow where the
//   worst pixel's colour lies.
// - above, the title: the request's phrases, then what is plotted, the
//   worst value and where, and how many pixels are beyond their bound if
//   any.
// Text is stb_easy_font scaled with the picture (one font pixel per 128
// pixels of its smaller side, 1 to 8), the title smaller where it would not
// fit in two lines (four at the smallest); a picture too small for them
// loses the labels, then the title ("..." where a line is cut), never the
// colours. Fails (Misuse)
// for a side of 0 or over kMaxRenderSide, or a pixel count unlike
// width * height.
Result<Rgba8> error_heatmap(const HeatmapRequest& request);

}  // namespace phongc::image
