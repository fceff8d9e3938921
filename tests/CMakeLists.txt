include(GoogleTest)

# phongc_test(NAME SOURCES... LIBS ...): one GoogleTest executable, tests
# registered one by one with ctest.
function(phongc_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE PHONGC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(TARGET phongc)
    target_compile_definitions(${name} PRIVATE PHONGC_BINARY="$<TARGET_FILE:phongc>")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

foreach(dir common load analyse emit compile reference compare run pipeline integration)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt AND NOT dir IN_LIST PHONGC_SKIP)
    add_subdirectory(${dir})
  endif()
endforeach()
