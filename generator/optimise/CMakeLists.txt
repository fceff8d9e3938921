phongc_stage(optimise SOURCES optimise.cpp DEPENDS phongc_common phongc_spirv SPIRV-Tools-opt SPIRV-Tools-static)
