# The published schemas (schemas/*.schema.json) against the loader.
#  - schema_loader_agreement: every scene and samples file under tests/ and
#    examples/ gets the same verdict from python3-jsonschema and from the
#    loader (load_verdict), except files declared to exercise a rule JSON
#    Schema cannot say (the table in schema_rules.py).
#  - reflection_schema: schemas/reflection.schema.json accepts the reflection
#    of every example's every stage (generated/, which the golden test keeps
#    current) and refuses broken copies of it.
# schema_examples (tests/load) holds the schemas to the data files' verdicts.
add_executable(load_verdict load_verdict.cpp)
target_link_libraries(load_verdict PRIVATE phongc_load)

add_test(NAME schema_loader_agreement
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/agreement.py ${PROJECT_SOURCE_DIR} $<TARGET_FILE:load_verdict>)
# The script exits 77 when python3-jsonschema is not installed.
set_tests_properties(schema_loader_agreement PROPERTIES SKIP_RETURN_CODE 77)

add_test(NAME reflection_schema COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_reflection.py ${PROJECT_SOURCE_DIR})
set_tests_properties(reflection_schema PROPERTIES SKIP_RETURN_CODE 77)
