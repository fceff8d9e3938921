phongc_stage(values SOURCES values.cpp held.cpp
  PUBLIC phongc_analyse phongc_common phongc_scene PRIVATE phongc_reference fmt::fmt)
