# cmake -DLIBRARY=libphongc.so -DNM=nm -DOBJDUMP=objdump -DSONAME=libphongc.so.X -P shared_exports_test.cmake:
# the shared library exports what phongc.hpp marks PHONGC_API and nothing
# else (no stage's, glslang's, SPIRV-Tools', fmt's or the standard
# library's symbol), and carries its SONAME.
cmake_minimum_required(VERSION 3.25)
execute_process(COMMAND ${NM} -D --defined-only -C ${LIBRARY} OUTPUT_VARIABLE symbols COMMAND_ERROR_IS_FATAL ANY)
string(REGEX REPLACE "\n$" "" symbols "${symbols}")
string(REPLACE "\n" ";" symbols "${symbols}")
# "0000000000001234 T phongc::version[abi:cxx11]()": the name.
list(TRANSFORM symbols REPLACE "^[0-9a-f]* [A-Za-z] " "")
set(others ${symbols})
list(FILTER others EXCLUDE REGEX "^phongc::(version\\[|CompileOptions::|CompileResult::|Compiler::)")
if(others)
  list(JOIN others "\n  " others)
  message(FATAL_ERROR "${LIBRARY} exports more than phongc's API:\n  ${others}")
endif()
foreach(needed "phongc::Compiler::build(" "phongc::Compiler::build_many(" "phongc::CompileOptions::operator==(")
  string(FIND "${symbols}" "${needed}" at)
  if(at LESS 0)
    message(FATAL_ERROR "${LIBRARY} does not export ${needed}...:\n${symbols}")
  endif()
endforeach()
list(LENGTH symbols count)
message(STATUS "${count} symbols exported")

execute_process(COMMAND ${OBJDUMP} -p ${LIBRARY} OUTPUT_VARIABLE headers COMMAND_ERROR_IS_FATAL ANY)
string(REPLACE "." "\\." soname_pattern "${SONAME}")
if(NOT headers MATCHES "\n +SONAME +${soname_pattern}\n")
  message(FATAL_ERROR "${LIBRARY}'s SONAME is not ${SONAME}:\n${headers}")
endif()
