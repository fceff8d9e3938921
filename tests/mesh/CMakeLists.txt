# Meshes: the procedural ones, and OBJ and glTF files through their loaders.
phongc_test(test_mesh SOURCES mesh_test.cpp mesh_safety_test.cpp framing_test.cpp LIBS phongc_mesh nlohmann_json::nlohmann_json)
target_include_directories(test_mesh PRIVATE ${PROJECT_SOURCE_DIR}/tests)
