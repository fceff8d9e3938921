phongc_test(test_pipeline SOURCES pipeline_test.cpp LIBS phongc_pipeline phongc_load)
target_include_directories(test_pipeline PRIVATE ${PROJECT_SOURCE_DIR}/tests)
