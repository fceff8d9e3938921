phongc_stage(values SOURCES values.cpp held.cpp DEPENDS phongc_analyse phongc_scene phongc_reference fmt::fmt)
