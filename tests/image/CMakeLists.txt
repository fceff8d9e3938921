# PNG encoding and decoding, sRGB, and the error / bound heatmap.
phongc_test(test_image SOURCES image_test.cpp LIBS phongc_image)
