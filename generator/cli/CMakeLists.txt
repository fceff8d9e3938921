add_executable(phongc main.cpp support.cpp build_command.cpp run_command.cpp check_command.cpp render_command.cpp explain_command.cpp diagnostics_command.cpp)
target_link_libraries(phongc PRIVATE phongc_load phongc_pipeline phongc_values phongc_mesh phongc_image CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
target_compile_definitions(phongc PRIVATE PHONGC_VERSION="${PROJECT_VERSION}")
