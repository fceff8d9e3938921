phongc_stage(compile SOURCES compile.cpp
  DEPENDS phongc_common glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits)
