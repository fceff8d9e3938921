# 8-bit images as PNG (libpng) and a bitmap font for text in them: what
# `phongc render` writes and the report's plots use.
find_package(PNG REQUIRED)
phongc_stage(image SOURCES png.cpp font.cpp heatmap.cpp DEPENDS phongc_common fmt::fmt PNG::PNG)
