# PNG encoding and decoding, sRGB, and the error / bound heatmap; the PNGs
# of every kind a texture may be are written with libpng's own writer.
find_package(PNG REQUIRED)
phongc_test(test_image SOURCES image_test.cpp png_read_test.cpp LIBS phongc_image PNG::PNG)
