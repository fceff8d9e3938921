phongc_stage(analyse SOURCES analyse.cpp uniform_layout.cpp DEPENDS phongc_common phongc_scene fmt::fmt)
