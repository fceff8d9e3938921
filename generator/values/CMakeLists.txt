phongc_stage(values SOURCES values.cpp DEPENDS phongc_analyse phongc_scene fmt::fmt)
