phongc_stage(compile SOURCES compile.cpp
  PUBLIC phongc_common PRIVATE glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits)
