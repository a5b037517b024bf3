# slvm: the Shading Language compiler, the compiled-program format and tools.
# It depends on nothing else of ours.

add_library(slvm_program STATIC
  program.cpp
  slo.cpp
)
target_include_directories(slvm_program PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)

add_library(slvm_compiler STATIC
  compiler/ast.cpp
  compiler/builtins.cpp
  compiler/codegen.cpp
  compiler/compiler.cpp
  compiler/constfold.cpp
  compiler/diagnostics.cpp
  compiler/find_shader.cpp
  compiler/hints.cpp
  compiler/lexer.cpp
  compiler/optimize.cpp
  compiler/parser.cpp
  compiler/preprocess.cpp
  compiler/storage.cpp
  compiler/typecheck.cpp
)
target_include_directories(slvm_compiler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/.. PRIVATE ${MCPP_INCLUDE_DIR})
target_link_libraries(slvm_compiler PUBLIC slvm_program PRIVATE ${MCPP_LIBRARY})
# Where the standard shaders are: installed, relative to the executable, else
# in the source tree.
set_property(SOURCE compiler/find_shader.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  REYES_SHADERS_FROM_BIN="${REYES_SHADERS_FROM_BIN}" REYES_SHADER_SOURCE_DIR="${CMAKE_SOURCE_DIR}/shaders")
# builtins.cpp expands slvm/builtins.def: rebuild when the table changes.
set_property(SOURCE compiler/builtins.cpp APPEND PROPERTY OBJECT_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/builtins.def)

add_executable(slc tools/slc.cpp)
target_link_libraries(slc PRIVATE slvm_compiler CLI11::CLI11)

# Fuzzing builds instrument the compiler so libFuzzer sees its coverage.
if(REYES_FUZZ)
  target_compile_options(slvm_program PRIVATE -fsanitize=fuzzer-no-link)
  target_compile_options(slvm_compiler PRIVATE -fsanitize=fuzzer-no-link)
endif()
