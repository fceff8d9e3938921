phongc_stage(pipeline SOURCES pipeline.cpp choose.cpp render_check.cpp view.cpp texture_model.cpp
  DEPENDS phongc_analyse phongc_emit phongc_compile phongc_optimise phongc_values phongc_bound phongc_run phongc_reference phongc_compare phongc_mesh)
