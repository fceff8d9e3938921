phongc_stage(compare SOURCES compare.cpp metrics.cpp spread.cpp tolerance.cpp verdict.cpp DEPENDS phongc_scene phongc_reference)
