phongc_test(test_pipeline SOURCES pipeline_test.cpp texture_model_test.cpp view_test.cpp LIBS phongc_pipeline phongc_load phongc_mesh)
target_include_directories(test_pipeline PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# The vertex and fragment shaders link, and their SPIR-V interfaces agree
# (read with the SPIR-V reader, generator/spirv).
phongc_test(test_stage_interface SOURCES stage_interface_test.cpp
  LIBS phongc_load phongc_pipeline phongc_compile phongc_spirv)
target_include_directories(test_stage_interface PRIVATE ${PROJECT_SOURCE_DIR}/tests)
