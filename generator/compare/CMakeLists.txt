phongc_stage(compare SOURCES compare.cpp metrics.cpp spread.cpp tolerance.cpp verdict.cpp
  PUBLIC phongc_common phongc_scene)
