# Plots of measurements (PNG), for reports on the generated variants.
find_package(PNG REQUIRED)
phongc_stage(report SOURCES plot.cpp font.cpp DEPENDS phongc_common PNG::PNG)
