# Meshes for `phongc render`: procedural ones, and files read by Debian's
# tinyobjloader (libtinyobjloader-dev) and tinygltf (libtinygltf-dev).
find_package(tinyobjloader CONFIG REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)
phongc_stage(mesh SOURCES mesh.cpp procedural.cpp obj.cpp gltf.cpp gltf_folder.cpp framing.cpp
  PUBLIC phongc_common PRIVATE phongc_load TinyGLTF::TinyGLTF fmt::fmt tinyobjloader::tinyobjloader)
