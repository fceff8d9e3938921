# bench/plot_accuracy.py on the committed CSV (docs/accuracy.md's plot, and the
# Pareto front the report printed) and on rows made by hand. Debian's
# interpreter: setup.sh installs python3-matplotlib for it, which a python3
# earlier on PATH (pyenv, a virtual environment) may lack.
find_program(DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME plot_accuracy
  COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/plot_accuracy_test.py ${PROJECT_SOURCE_DIR})

# bench/campaign.py's recovery (a crash, a hang, --resume) against a stand-in
# for fuzz_scenes; the real campaign is docs/accuracy.md's "Randomised differential testing".
add_test(NAME campaign_recovery
  COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/campaign_test.py ${PROJECT_SOURCE_DIR})

# A fixed-seed chunk of the campaign on lavapipe, every tier: docs/accuracy.md reports
# the 10,000-scene run; this one is what CI's time allows.
if(PHONGC_BENCHMARKS)
  add_test(NAME campaign_fixed_seeds
    COMMAND ${DEBIAN_PYTHON3} ${PROJECT_SOURCE_DIR}/bench/campaign.py --fuzz-scenes $<TARGET_FILE:fuzz_scenes>
            --first-seed 2026001 --count 150 --chunk 50 --log ${CMAKE_CURRENT_BINARY_DIR}/campaign.jsonl)
  set_tests_properties(campaign_fixed_seeds PROPERTIES TIMEOUT 1800)
endif()
