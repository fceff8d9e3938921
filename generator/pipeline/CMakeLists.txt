phongc_stage(pipeline SOURCES pipeline.cpp
  DEPENDS phongc_analyse phongc_emit phongc_compile phongc_optimise phongc_run phongc_reference phongc_compare)
