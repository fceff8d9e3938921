#pragma once
// Where each part of the heatmap goes (heatmap.h): the picture, the colour
// bar beside it with its labels, the title above. Apart from the drawing so
// that the sizes are worked out once, in pixels of the whole image.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "image/diff_scale.h"

namespace phongc::image {

struct Box {
  int left = 0, top = 0, right = 0, bottom = 0;  // Right and bottom exclusive.
  bool contains(int x, int y) const { return x >= left && x < right && y >= top && y < bottom; }
};

struct PlacedLabel {
  int top = 0;  // Of the glyphs; the left is the column's.
  std::string text;
};

// The swatch's label: outside the bound, whatever the scale plots.
inline constexpr std::string_view kBeyondLabel = ">bound";

struct HeatmapLayout {
  Box size;       // The whole image, from (0, 0).
  Box picture;    // The render's pixels, one to one.
  int scale = 1;  // The legend's font pixels (and the ring's size).
  Box bar;        // The colour bar, 0 at its bottom row and 1 at its top.
  // Ticks, labels and the swatch: where the picture is tall enough for them.
  bool labelled = false;
  int major_tick = 0, minor_tick = 0;  // Lengths, right of the bar.
  int label_left = 0;
  std::vector<PlacedLabel> labels;  // The ticks' labels that fit, none overlapping.
  Box swatch;                       // kBeyondBound, under the bar.
  int title_scale = 1;
  int title_left = 0;
  std::vector<PlacedLabel> title;  // Its lines, top to bottom.
};

// The row of `bar` at `position` (0: its bottom row, 1: its top row).
int bar_row(const Box& bar, double position);

// The layout for a width x height render (each 1 to kMaxRenderSide, so every
// coordinate fits an int) on `scale`: `rendered` and then `plotted`, each
// wrapped between its phrases, make the title.
HeatmapLayout heatmap_layout(std::uint32_t width, std::uint32_t height, DiffScale scale,
                             const std::vector<std::string>& rendered, const std::vector<std::string>& plotted);

}  // namespace phongc::image
