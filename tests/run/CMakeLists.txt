phongc_test(test_run SOURCES run_test.cpp LIBS phongc_run phongc_compile)
# The renderer (run/render.h) with hand-written shaders.
phongc_test(test_render SOURCES render_test.cpp LIBS phongc_run phongc_compile)
target_include_directories(test_render PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# Work past its timeout: a probe that runs for many seconds under a timeout of one.
phongc_test(test_run_timeout SOURCES timeout_test.cpp LIBS phongc_run phongc_compile)
target_include_directories(test_run PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_include_directories(test_run_timeout PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# The driver's compile as the run stage reports it (run/timing.h), and what
# the environment says of Mesa's disk cache when a device opens.
phongc_test(test_pipeline_creation SOURCES pipeline_creation_test.cpp LIBS phongc_run phongc_compile)
target_include_directories(test_pipeline_creation PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# The driver's compile of a 16 + 16-light fp64 probe (stable power) within 3x
# of its fp32 twin's, cold: `phongc run` in fresh processes, Mesa's disk cache off.
add_test(NAME compile_ratio_fp64_fp32
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/compile_ratio_test.py $<TARGET_FILE:phongc> ${PROJECT_SOURCE_DIR})
set_tests_properties(compile_ratio_fp64_fp32 PROPERTIES SKIP_RETURN_CODE 77)
