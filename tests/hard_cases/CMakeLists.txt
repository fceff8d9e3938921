phongc_test(test_hard_cases SOURCES highlight_test.cpp corpus_test.cpp LIBS phongc_pipeline)
target_include_directories(test_hard_cases PRIVATE ${PROJECT_SOURCE_DIR}/tests)
