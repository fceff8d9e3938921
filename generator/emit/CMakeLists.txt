set(template_dir ${PROJECT_SOURCE_DIR}/templates)
set(templates
  ${template_dir}/lighting.glsl.mustache
  ${template_dir}/fragment.glsl.mustache
  ${template_dir}/vertex.glsl.mustache
  ${template_dir}/probe.comp.mustache)
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/templates.cpp)
add_custom_command(
  OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${embedded} "-DTEMPLATES=${templates}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_templates.cmake
  DEPENDS ${templates} ${CMAKE_CURRENT_SOURCE_DIR}/embed_templates.cmake
  COMMENT "Embedding GLSL templates"
  VERBATIM)

phongc_stage(emit
  SOURCES emit.cpp print_graph.cpp glsl_literal.cpp values_header.cpp interface.cpp reflection.cpp ${embedded}
  PUBLIC phongc_analyse phongc_common phongc_graph PRIVATE phongc_spirv fmt::fmt nlohmann_json::nlohmann_json)
target_include_directories(phongc_emit PRIVATE ${KAINJOW_MUSTACHE_INCLUDE_DIR})
