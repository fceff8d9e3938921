phongc_stage(optimise SOURCES optimise.cpp DEPENDS phongc_common SPIRV-Tools-opt SPIRV-Tools-static)
