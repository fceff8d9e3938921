phongc_stage(load
  SOURCES line_index.cpp located_json.cpp checker.cpp suggest.cpp read_file.cpp load_scene.cpp load_samples.cpp
  PUBLIC phongc_common phongc_scene nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
