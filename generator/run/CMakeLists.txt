# SPIRV-Tools validates each probe before the driver sees it: drivers need not
# survive malformed SPIR-V.
phongc_stage(run SOURCES run.cpp spirv_check.cpp validation.cpp keep_loaded.cpp
  DEPENDS phongc_common phongc_scene Vulkan::Vulkan fmt::fmt SPIRV-Tools-static)
