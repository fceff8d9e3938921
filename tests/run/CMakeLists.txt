phongc_test(test_run SOURCES run_test.cpp LIBS phongc_run phongc_compile)
# The renderer (run/render.h) with hand-written shaders.
phongc_test(test_render SOURCES render_test.cpp LIBS phongc_run phongc_compile)
target_include_directories(test_render PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# Work past its timeout: a probe that runs for many seconds under a timeout of one.
phongc_test(test_run_timeout SOURCES timeout_test.cpp LIBS phongc_run phongc_compile)
target_include_directories(test_run PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_include_directories(test_run_timeout PRIVATE ${PROJECT_SOURCE_DIR}/tests)
