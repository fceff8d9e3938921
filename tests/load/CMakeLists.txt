phongc_test(test_load
  SOURCES located_json_test.cpp scene_valid_test.cpp scene_invalid_test.cpp samples_test.cpp data_files_test.cpp
          suggest_test.cpp robustness_test.cpp
  LIBS phongc_load)

add_test(NAME schema_examples
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/schema/check_schema.py ${PROJECT_SOURCE_DIR})
# The script exits 77 when python3-jsonschema is not installed.
set_tests_properties(schema_examples PROPERTIES SKIP_RETURN_CODE 77)
