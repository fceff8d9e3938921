phongc_stage(analyse SOURCES analyse.cpp uniform_layout.cpp PUBLIC phongc_common phongc_scene PRIVATE fmt::fmt)
