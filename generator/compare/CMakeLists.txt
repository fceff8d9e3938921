phongc_stage(compare SOURCES compare.cpp metrics.cpp spread.cpp tolerance.cpp DEPENDS phongc_scene phongc_reference)
