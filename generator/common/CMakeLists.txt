phongc_stage(common SOURCES diagnostic.cpp atomic_output.cpp target_env.cpp precision.cpp DEPENDS fmt::fmt nlohmann_json::nlohmann_json)
