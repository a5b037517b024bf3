# slvm/vm: the SIMD shading interpreter, its built-in library and slshade.
# Depends only on the compiled-program format (and the compiler for slshade).

add_library(slvm_vm STATIC
  builtins_color.cpp
  builtins_derivatives.cpp
  builtins_extensions.cpp
  builtins_geometry.cpp
  builtins_math.cpp
  builtins_noise.cpp
  builtins_query.cpp
  builtins_shading.cpp
  builtins_string.cpp
  builtins_texture.cpp
  derivatives.cpp
  interpreter.cpp
  lights.cpp
  noise.cpp
  profile.cpp
  profile_hints.cpp
  profile_report.cpp
  renderer_services.cpp
  shader.cpp
  shading_grid.cpp
  test_grid.cpp
  vmmath.cpp
)
target_include_directories(slvm_vm PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(slvm_vm PUBLIC slvm_program)
# The per-point loops over component planes are the interpreter's hot code:
# -O3 lets gcc vectorise them with run-time alias checks (-O2's very cheap
# cost model refuses any loop that needs one); without errno, sqrt is one
# instruction that vectorises, and without FP traps selects between computed
# values (x > 0 ? a / b : 0) if-convert.
target_compile_options(slvm_vm PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3> -fno-math-errno -fno-trapping-math)

# slshade: run one shader on a synthetic grid.
add_executable(slshade_vm slshade.cpp)
set_target_properties(slshade_vm PROPERTIES OUTPUT_NAME slshade)
target_link_libraries(slshade_vm PRIVATE slvm_vm slvm_texture slvm_compiler CLI11::CLI11)
