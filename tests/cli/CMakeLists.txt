# generator/cli, the commands' library (phongc_cli), without a device or a
# process: check's reports written from results made by hand.
phongc_test(test_cli SOURCES check_report_test.cpp LIBS phongc_cli)
target_include_directories(test_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# Depfiles round-trip through GNU Make and Ninja: every printable ASCII
# character and a tab in a scene's name and in -MT's target, each read back
# unchanged as one rule with one prerequisite, or refused (P1305) where no
# spelling reads right for both (issue 19, item 4). Python 3 stdlib only;
# setup.sh installs make and ninja-build.
find_program(PHONGC_GNU_MAKE NAMES make gmake REQUIRED)
find_program(PHONGC_NINJA NAMES ninja ninja-build REQUIRED)
add_test(NAME depfile_roundtrip
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/depfile_roundtrip_test.py $<TARGET_FILE:phongc> ${PROJECT_SOURCE_DIR}
          --make ${PHONGC_GNU_MAKE} --ninja ${PHONGC_NINJA})
set_tests_properties(depfile_roundtrip PROPERTIES TIMEOUT 300)
