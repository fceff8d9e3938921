phongc_stage(compare SOURCES compare.cpp spread.cpp tolerance.cpp DEPENDS phongc_scene)
