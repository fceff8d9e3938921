phongc_stage(optimise SOURCES optimise.cpp
  PUBLIC phongc_common PRIVATE phongc_spirv SPIRV-Tools-opt SPIRV-Tools-static)
