phongc_test(test_pipeline SOURCES pipeline_test.cpp texture_model_test.cpp view_test.cpp LIBS phongc_pipeline phongc_load phongc_mesh)
target_include_directories(test_pipeline PRIVATE ${PROJECT_SOURCE_DIR}/tests)
