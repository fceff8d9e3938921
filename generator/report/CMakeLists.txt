# Plots of measurements (PNG), for reports on the generated variants.
phongc_stage(report SOURCES plot.cpp DEPENDS phongc_common phongc_image)
