add_executable(phongc main.cpp help.cpp support.cpp build_command.cpp build_many.cpp build_outputs.cpp depfile.cpp run_command.cpp check_command.cpp check_report.cpp render_command.cpp explain_command.cpp diagnostics_command.cpp)
target_link_libraries(phongc PRIVATE phongc_library phongc_common phongc_scene phongc_load phongc_analyse phongc_graph
  phongc_compare phongc_run phongc_pipeline phongc_values phongc_mesh phongc_image CLI11::CLI11 fmt::fmt
  nlohmann_json::nlohmann_json)
# The command-line layer's own headers; every stage header comes from a linked stage.
target_include_directories(phongc PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(phongc PRIVATE PHONGC_VERSION="${PROJECT_VERSION}")
# phongc::phongc in this tree and in the installed package (cmake/phongc_package.cmake).
add_executable(phongc::phongc ALIAS phongc)
