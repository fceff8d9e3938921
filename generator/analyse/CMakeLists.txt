phongc_stage(analyse SOURCES analyse.cpp DEPENDS phongc_common phongc_scene fmt::fmt)
