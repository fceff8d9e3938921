# cmake -DOUTPUT=file.cpp -DTEMPLATES="a;b" -P embed_templates.cmake
# Embeds each template as a string_view named after its file's first word
# (lighting.glsl.mustache -> lighting), so phongc needs no files at run time.
set(body "// Generated from templates/ by embed_templates.cmake. Do not edit.\n")
string(APPEND body "#include \"emit/templates.h\"\n\nnamespace phongc::templates {\n")
foreach(path IN LISTS TEMPLATES)
  get_filename_component(file "${path}" NAME)
  string(REGEX REPLACE "\\..*$" "" id "${file}")
  file(READ "${path}" text)
  if(text MATCHES "\\)phongc_template\"")
    message(FATAL_ERROR "${path} contains the raw-string delimiter")
  endif()
  string(APPEND body "const std::string_view ${id} = R\"phongc_template(${text})phongc_template\";\n")
endforeach()
string(APPEND body "}  // namespace phongc::templates\n")
file(WRITE "${OUTPUT}.tmp" "${body}")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
