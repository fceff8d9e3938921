# 8-bit images as PNG (libpng) and text in them (stb_easy_font, header only,
# from Debian's libstb-dev): what `phongc render` writes.
find_package(PNG REQUIRED)
find_path(STB_INCLUDE_DIR stb/stb_easy_font.h REQUIRED)
phongc_stage(image SOURCES png.cpp rgba8.cpp text.cpp diff_scale.cpp heatmap.cpp heatmap_layout.cpp
  PUBLIC phongc_common PRIVATE PNG::PNG fmt::fmt)
target_include_directories(phongc_image PRIVATE ${STB_INCLUDE_DIR})
