# SPIRV-Tools validates each module before the driver sees it: drivers need
# not survive malformed SPIR-V; spirv_check reads it with phongc_spirv. device.cpp opens the device both runners use
# (run.cpp: the compute probe; render.cpp: the graphics pipeline).
phongc_stage(run SOURCES run.cpp render.cpp device.cpp memory.cpp timestamps.cpp spirv_check.cpp validation.cpp
                  keep_loaded.cpp
  PUBLIC phongc_common phongc_mesh phongc_scene phongc_spirv Vulkan::Vulkan fmt::fmt PRIVATE SPIRV-Tools-static)
