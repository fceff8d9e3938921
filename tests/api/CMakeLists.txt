# The C++ library (phongc/phongc.hpp): builds, diagnostics, threads, the cache.
phongc_test(test_api SOURCES compiler_test.cpp cache_test.cpp
  LIBS phongc::library phongc_load phongc_pipeline nlohmann_json::nlohmann_json)
# cache_test reads the cache's own header: a white-box test of a part the library keeps private.
target_include_directories(test_api PRIVATE ${PROJECT_SOURCE_DIR}/generator/api/internal ${PROJECT_SOURCE_DIR}/tests)
